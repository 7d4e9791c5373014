// shader_folders_test.cpp: the artist's shader folders (live/shader_folders.hpp): a
// copy of the shipped shaders lands whole under the data folder as my-shaders, then
// my-shaders-2; names come back as "shipped" or the folder's name; a preset keeps the
// name it was saved with, and `preset check` warns when that folder is not here.
// Not the editor's switch between folders (the window test saves through it).
#include "live/shader_folders.hpp"
#include "presets/preset.hpp"
#include "renderer/shader_files.hpp"
#include "tests/cli_runner.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace furlab;
namespace fs = std::filesystem;

TEST(ShaderFolders, ACopyIsWholeAndNamedAfterTheOnesBefore) {
    const fs::path root = test::fresh_dir("shader-folders") / "shaders";
    const std::optional<fs::path> shipped = shipped_shader_dir();
    ASSERT_TRUE(shipped);
    EXPECT_TRUE(is_shipped_shader_dir(*shipped));
    EXPECT_TRUE(is_shipped_shader_dir(*shipped / "." ));
    std::string error;
    const std::optional<fs::path> first = copy_shader_folder(*shipped, root, error);
    ASSERT_TRUE(first) << error;
    EXPECT_EQ(*first, root / "my-shaders");
    EXPECT_EQ(list_shader_files(*first).size(), list_shader_files(*shipped).size());
    EXPECT_FALSE(is_shipped_shader_dir(*first));
    const std::optional<fs::path> second = copy_shader_folder(*shipped, root, error);
    ASSERT_TRUE(second) << error;
    EXPECT_EQ(*second, root / "my-shaders-2");
    EXPECT_EQ(user_shader_folders(root), (std::vector<std::string>{"my-shaders", "my-shaders-2"}));
    EXPECT_EQ(shader_folder_name(*shipped, root), "shipped");
    EXPECT_EQ(shader_folder_name(*first, root), "my-shaders");
    EXPECT_TRUE(shader_folder_exists("my-shaders", root));
    EXPECT_TRUE(shader_folder_exists("shipped", root));
    EXPECT_TRUE(shader_folder_exists("", root));
    EXPECT_FALSE(shader_folder_exists("someone-elses", root));
    EXPECT_FALSE(copy_shader_folder(root / "absent", root, error));
    EXPECT_NE(error.find("no shader files to copy"), std::string::npos) << error;
    fs::remove_all(root.parent_path());
}

TEST(ShaderFolders, APresetKeepsItsShaderFolderAndCheckSaysWhenItIsMissing) {
    const fs::path dir = test::fresh_dir("shader-folder-preset");
    Preset p{"mine", "", default_params(), "someone-elses"};
    std::string error;
    ASSERT_TRUE(save_preset_file((dir / "mine.json").string(), p, error)) << error;
    const PresetLoad back = load_preset_file((dir / "mine.json").string());
    ASSERT_TRUE(back.ok);
    EXPECT_EQ(back.preset.shaders, "someone-elses");
    setenv("XDG_DATA_HOME", (dir / "data").c_str(), 1);
    test::CliRun r = test::run_cli({"preset", "check", (dir / "mine.json").string()});
    EXPECT_EQ(r.rc, 0) << r.out;
    EXPECT_NE(r.out.find("/shaders: the shader folder \"someone-elses\" it was made with is not here"),
              std::string::npos)
        << r.out;
    p.shaders = "shipped";
    ASSERT_TRUE(save_preset_file((dir / "mine.json").string(), p, error)) << error;
    r = test::run_cli({"preset", "check", (dir / "mine.json").string()});
    EXPECT_NE(r.out.find("mine.json: ok"), std::string::npos) << r.out;
    unsetenv("XDG_DATA_HOME");
    test::write_bytes(dir / "bad.json", R"({"format": "furlab-preset", "version": 1, "shaders": 3})");
    EXPECT_NE(load_preset_file((dir / "bad.json").string()).errors.at(0).find("/shaders: expected a string"),
              std::string::npos);
    fs::remove_all(dir);
}
