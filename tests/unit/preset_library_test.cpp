// preset_library_test.cpp: where presets live, without GL: the library test with
// relative, absolute, dotted and look-alike paths; the user folder from XDG_DATA_HOME
// or HOME; the listing of library and user folders; file names for preset names.
#include "presets/preset_library.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <optional>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

// Sets (or unsets, with nullopt) an environment variable for one scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
        if (const char* v = std::getenv(name)) old_ = v;
        if (value) ::setenv(name, value->c_str(), 1);
        else ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_) ::setenv(name_, old_->c_str(), 1);
        else ::unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

// Runs with the working directory at `dir`, then back.
struct ScopedCwd {
    explicit ScopedCwd(const fs::path& dir) : old(fs::current_path()) { fs::current_path(dir); }
    ~ScopedCwd() { fs::current_path(old); }
    fs::path old;
};

}  // namespace

TEST(PresetLibrary, AbsolutePathsInAndOutOfTheLibrary) {
    const fs::path dir = test::fresh_dir("library-abs");
    fs::create_directories(dir / "library" / "sub");
    fs::create_directories(dir / "library-old");
    EXPECT_TRUE(is_library_preset(dir / "library" / "a.json", dir / "library"));
    EXPECT_TRUE(is_library_preset(dir / "library" / "sub" / "b.json", dir / "library"));
    EXPECT_TRUE(is_library_preset(dir / "library" / "a.json", dir / "library/"));  // a trailing slash
    EXPECT_TRUE(is_library_preset(dir / "other" / ".." / "library" / "a.json", dir / "library"));
    // A string prefix, not a folder of it.
    EXPECT_FALSE(is_library_preset(dir / "library-old" / "a.json", dir / "library"));
    EXPECT_FALSE(is_library_preset(dir / "a.json", dir / "library"));
    EXPECT_FALSE(is_library_preset(dir / "library" / ".." / "a.json", dir / "library"));
    EXPECT_FALSE(is_library_preset(dir / "library", dir / "library")) << "the folder itself is no preset";
    EXPECT_FALSE(is_library_preset(dir / "library" / "a.json", fs::path())) << "no library holds nothing";
    EXPECT_FALSE(is_library_preset(fs::path(), dir / "library"));
    fs::remove_all(dir);
}

TEST(PresetLibrary, RelativePathsAndLinks) {
    const fs::path dir = test::fresh_dir("library-rel");
    fs::create_directories(dir / "library");
    std::ofstream(dir / "library" / "a.json") << "{}";
    fs::create_directory_symlink(dir / "library", dir / "link");
    ScopedCwd cwd(dir);
    EXPECT_TRUE(is_library_preset("library/a.json", dir / "library"));
    EXPECT_TRUE(is_library_preset("./library/a.json", "library"));
    EXPECT_TRUE(is_library_preset(dir / "library" / "a.json", "library"));
    EXPECT_TRUE(is_library_preset("link/a.json", dir / "library")) << "through a link to the library";
    EXPECT_FALSE(is_library_preset("a.json", "library"));
    EXPECT_FALSE(is_library_preset("library/../a.json", "library"));
    fs::remove_all(dir);
}

TEST(PresetLibrary, TheShippedLibraryIsFoundAndHoldsItsFiles) {
    const fs::path lib = library_preset_dir();
    ASSERT_FALSE(lib.empty());
    EXPECT_TRUE(fs::exists(lib / "windswept.json"));
    EXPECT_TRUE(is_library_preset(lib / "windswept.json"));
    EXPECT_FALSE(is_library_preset(fs::temp_directory_path() / "windswept.json"));
}

TEST(PresetLibrary, UserFolderFromXdgDataHomeOrHome) {
    {
        ScopedEnv xdg("XDG_DATA_HOME", "/data/x"), home("HOME", "/home/h");
        EXPECT_EQ(user_preset_dir(), fs::path("/data/x/furlab/presets"));
    }
    {
        ScopedEnv xdg("XDG_DATA_HOME", ""), home("HOME", "/home/h");  // empty counts as unset
        EXPECT_EQ(user_preset_dir(), fs::path("/home/h/.local/share/furlab/presets"));
    }
    {
        ScopedEnv xdg("XDG_DATA_HOME", std::nullopt), home("HOME", "/home/h");
        EXPECT_EQ(user_preset_dir(), fs::path("/home/h/.local/share/furlab/presets"));
    }
    {
        ScopedEnv xdg("XDG_DATA_HOME", std::nullopt), home("HOME", std::nullopt);
        EXPECT_TRUE(user_preset_dir().empty());
    }
}

TEST(PresetLibrary, ListsTheLibraryThenTheUserFolderEachSorted) {
    const fs::path dir = test::fresh_dir("library-scan");
    fs::create_directories(dir / "lib");
    fs::create_directories(dir / "user");
    std::ofstream(dir / "lib" / "b.json")
        << R"({"format":"furlab-preset","version":1,"name":"Bee","description":"Striped.","params":{}})";
    std::ofstream(dir / "lib" / "a.json") << "not json";
    std::ofstream(dir / "lib" / "a.png") << "";
    std::ofstream(dir / "user" / "mine.json") << R"({"format":"furlab-preset","version":1,"params":{}})";
    const std::vector<PresetEntry> l = scan_presets(dir / "lib", dir / "user");
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l[0].name, "a");  // does not load: its file name
    EXPECT_TRUE(l[0].library);
    EXPECT_EQ(l[1].path, (dir / "lib" / "b.json").string());
    EXPECT_TRUE(l[1].library);
    EXPECT_EQ(l[2].name, "mine");  // no name of its own
    EXPECT_FALSE(l[2].library);
    // The description from the file; the thumbnail where a .png sits beside it.
    EXPECT_EQ(l[1].description, "Striped.");
    EXPECT_EQ(l[0].thumbnail, (dir / "lib" / "a.png").string());
    EXPECT_EQ(l[1].thumbnail, "");
    EXPECT_EQ(l[2].description, "");
    EXPECT_TRUE(scan_presets(dir / "missing", fs::path()).empty());
    fs::remove_all(dir);
}

TEST(PresetLibrary, SlugIsLowerCaseLettersDigitsAndSingleDashes) {
    EXPECT_EQ(slug("Long Shaggy"), "long-shaggy");
    EXPECT_EQ(slug("  Fox -- 2 (tone)  "), "fox-2-tone");
    EXPECT_EQ(slug("ABC123"), "abc123");
    EXPECT_EQ(slug("../../etc/passwd"), "etc-passwd");
    EXPECT_EQ(slug(""), "preset");
    EXPECT_EQ(slug("***"), "preset");
    EXPECT_EQ(slug("über"), "ber");  // bytes outside ASCII are separators
}

// Every preset furlab ships has a description and a thumbnail beside it (the editor's
// list shows both when the pointer rests on an entry).
TEST(PresetLibrary, EveryShippedPresetHasADescriptionAndAThumbnail) {
    const std::vector<PresetEntry> l = scan_presets(library_preset_dir(), fs::path());
    ASSERT_GE(l.size(), 6u);
    for (const PresetEntry& e : l) {
        EXPECT_FALSE(e.description.empty()) << e.path;
        EXPECT_EQ(e.thumbnail, thumbnail_path(e.path).string()) << e.path;
    }
}
