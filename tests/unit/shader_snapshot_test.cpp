// shader_snapshot_test.cpp: the last good copy of a shader folder, with real files:
// only the shader files are copied, a new copy replaces the old one whole, each
// folder has its own copy, and a missing copy is reported as none.
#include "live/shader_snapshot.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace furlab;
namespace fs = std::filesystem;

using test::read_all;

TEST(ShaderSnapshot, CopiesTheShaderFilesAndReplacesTheOldCopyWhole) {
    const fs::path root = fs::temp_directory_path() / ("furlab-snapshot-" + std::to_string(::getpid()));
    fs::remove_all(root);
    const fs::path a = root / "a", b = root / "b", config = root / "config";
    fs::create_directories(a);
    fs::create_directories(b);
    std::ofstream(a / "shell.vert") << "// vert 1\n";
    std::ofstream(a / "extra.glsl") << "// extra\n";
    std::ofstream(a / "notes.txt") << "not a shader\n";

    const fs::path snap = shader_snapshot_dir(config, a);
    EXPECT_NE(snap, shader_snapshot_dir(config, b)) << "each folder keeps its own copy";
    EXPECT_EQ(snap, shader_snapshot_dir(config, root / "b" / ".." / "a")) << "the same folder however it is named";
    EXPECT_FALSE(find_shader_snapshot(snap)) << "no copy yet";

    std::string error;
    ASSERT_TRUE(save_shader_snapshot(a, snap, error)) << error;
    ASSERT_TRUE(find_shader_snapshot(snap));
    EXPECT_EQ(read_all(snap / "shell.vert"), "// vert 1\n");
    EXPECT_TRUE(fs::exists(snap / "extra.glsl"));
    EXPECT_FALSE(fs::exists(snap / "notes.txt")) << "only shader files";

    // The next good build: a file gone from the folder is gone from the copy too.
    fs::remove(a / "extra.glsl");
    std::ofstream(a / "shell.vert", std::ios::trunc) << "// vert 2\n";
    ASSERT_TRUE(save_shader_snapshot(a, snap, error)) << error;
    EXPECT_EQ(read_all(snap / "shell.vert"), "// vert 2\n");
    EXPECT_FALSE(fs::exists(snap / "extra.glsl"));
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(snap.parent_path())) ++entries;
    EXPECT_EQ(entries, 1) << "no temporary or old copy is left beside it";
    fs::remove_all(root);
}
