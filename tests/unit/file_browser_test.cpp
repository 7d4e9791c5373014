// file_browser_test.cpp: the "Open model..." browser's rules without a window
// (ui/file_browser.hpp): which files it lists (the mesh formats that load, in any
// case; folders first, ".." above them; hidden entries left out), what a typed path
// does (a folder is browsed to, a mesh file chosen, anything else an error line),
// and the recent models list (most recent first, once each, cut short).
#include "ui/file_browser.hpp"

#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> names(const std::vector<BrowserEntry>& entries) {
    std::vector<std::string> out;
    for (const BrowserEntry& e : entries) out.push_back(e.folder ? e.name + "/" : e.name);
    return out;
}

fs::path sample_folder() {
    const fs::path d = test::fresh_dir("file-browser");
    for (const char* f : {"fox.obj", "Bear.GLB", "scene.gltf", "a.fbx", "b.ply", "c.stl", "d.dae", "notes.txt",
                          "fur.png", "preset.json", ".hidden.obj", "objfile"})
        std::ofstream(d / f) << "x";
    fs::create_directories(d / "meshes");
    fs::create_directories(d / "Zed");
    fs::create_directories(d / ".git");
    fs::create_directories(d / "folder.obj");  // a folder, whatever its name says
    return d;
}

}  // namespace

TEST(FileBrowser, KnowsTheMeshExtensionsInAnyCase) {
    for (const char* n : {"a.obj", "a.OBJ", "a.gltf", "a.glb", "a.Fbx", "a.ply", "a.stl", "a.dae", "/x/y/z.obj"})
        EXPECT_TRUE(is_mesh_file_name(n)) << n;
    for (const char* n : {"a.json", "a.png", "obj", "a.obj.txt", "", "a.", "a.3ds"}) EXPECT_FALSE(is_mesh_file_name(n)) << n;
}

TEST(FileBrowser, ListsFoldersThenMeshFilesAndNothingElse) {
    const fs::path d = sample_folder();
    std::string error;
    const std::vector<BrowserEntry> entries = list_folder(d, error);
    EXPECT_TRUE(error.empty()) << error;
    EXPECT_EQ(names(entries), (std::vector<std::string>{"../", "Zed/", "folder.obj/", "meshes/", "Bear.GLB", "a.fbx",
                                                        "b.ply", "c.stl", "d.dae", "fox.obj", "scene.gltf"}));
}

TEST(FileBrowser, TheRootHasNoParentAndAMissingFolderIsAnError) {
    std::string error;
    const std::vector<BrowserEntry> root = list_folder("/", error);
    ASSERT_FALSE(root.empty()) << error;
    EXPECT_NE(root.front().name, "..");
    EXPECT_TRUE(list_folder(test::fresh_dir("file-browser-gone") / "nope", error).empty());
    EXPECT_NE(error.find("nope"), std::string::npos) << error;
}

TEST(FileBrowser, TypedPathsBrowseFoldersAndChooseMeshFiles) {
    const fs::path d = sample_folder();
    FileBrowserState s;
    open_file_browser(s, d);
    EXPECT_TRUE(s.open);
    EXPECT_EQ(s.folder, d.lexically_normal());
    EXPECT_EQ(std::string(s.typed), d.lexically_normal().string());
    // A folder, relative to the current one: browsed to, shown in the path box.
    EXPECT_FALSE(enter_path(s, "meshes"));
    EXPECT_EQ(s.folder, (d / "meshes").lexically_normal());
    EXPECT_EQ(std::string(s.typed), (d / "meshes").lexically_normal().string());
    EXPECT_EQ(names(s.entries), (std::vector<std::string>{"../"}));
    EXPECT_FALSE(enter_path(s, ".."));
    EXPECT_EQ(s.folder, d.lexically_normal());
    // A mesh file: chosen, as an absolute path.
    std::optional<std::string> chosen = enter_path(s, "fox.obj");
    ASSERT_TRUE(chosen);
    EXPECT_EQ(*chosen, (d / "fox.obj").lexically_normal().string());
    chosen = enter_path(s, (d / "Bear.GLB").string());
    ASSERT_TRUE(chosen);
    // Not a mesh, or not there: one line, nothing chosen, the folder kept.
    EXPECT_FALSE(enter_path(s, "notes.txt"));
    EXPECT_NE(s.error.find("notes.txt: not a mesh file"), std::string::npos) << s.error;
    EXPECT_FALSE(enter_path(s, "missing.obj"));
    EXPECT_NE(s.error.find("missing.obj: no such file or folder"), std::string::npos) << s.error;
    EXPECT_EQ(s.folder, d.lexically_normal());
    EXPECT_FALSE(enter_path(s, ""));
}

TEST(FileBrowser, OpensInTheWorkingFolderWhenGivenNone) {
    FileBrowserState s;
    open_file_browser(s, fs::path());
    EXPECT_EQ(s.folder, fs::current_path().lexically_normal());
    open_file_browser(s, "/no/such/folder/anywhere");
    EXPECT_EQ(s.folder, fs::current_path().lexically_normal());
}

TEST(FileBrowser, RecentModelsAreMostRecentFirstOnceEachAndFew) {
    std::vector<std::string> recent;
    remember_model(recent, "/a.obj");
    remember_model(recent, "/b.obj");
    remember_model(recent, "/a.obj");
    EXPECT_EQ(recent, (std::vector<std::string>{"/a.obj", "/b.obj"}));
    for (int i = 0; i < 10; ++i) remember_model(recent, "/m" + std::to_string(i) + ".obj");
    ASSERT_EQ(recent.size(), kRecentModels);
    EXPECT_EQ(recent.front(), "/m9.obj");
    EXPECT_EQ(recent.back(), "/m" + std::to_string(10 - kRecentModels) + ".obj");
}

// For a map: the images (PNG, JPEG in any case) instead of the meshes, and a typed
// mesh is refused in a map's words.
TEST(FileBrowser, AMapsBrowserListsImagesAndChoosesThem) {
    const fs::path d = test::fresh_dir("file-browser-maps");
    for (const char* n : {"fur.PNG", "a.jpg", "b.jpeg", "fox.obj", "notes.txt", ".hidden.png"}) std::ofstream(d / n) << "x";
    fs::create_directories(d / "maps");
    for (const char* n : {"a.png", "a.JPG", "a.jpeg"}) EXPECT_TRUE(is_image_file_name(n)) << n;
    for (const char* n : {"a.obj", "a.tga", "png", "a.png.txt", ""}) EXPECT_FALSE(is_image_file_name(n)) << n;
    std::string error;
    EXPECT_EQ(names(list_folder(d, error, BrowseFor::map)),
              (std::vector<std::string>{"../", "maps/", "a.jpg", "b.jpeg", "fur.PNG"}));
    FileBrowserState s;
    open_file_browser(s, d, BrowseFor::map);
    EXPECT_EQ(s.what, BrowseFor::map);
    EXPECT_EQ(names(s.entries), (std::vector<std::string>{"../", "maps/", "a.jpg", "b.jpeg", "fur.PNG"}));
    std::optional<std::string> chosen = enter_path(s, "fur.PNG");
    ASSERT_TRUE(chosen);
    EXPECT_EQ(*chosen, (d / "fur.PNG").lexically_normal().string());
    EXPECT_FALSE(enter_path(s, "fox.obj"));
    EXPECT_NE(s.error.find("fox.obj: not an image furlab reads as a map (PNG or JPEG)"), std::string::npos) << s.error;
    fs::remove_all(d);
}
