// cli_shaders_test.cpp: `furlab shaders check` judges every file as rendering does,
// through the one reader and the include rule: a shell.frag with a NUL byte, one that
// is a folder, and an include of /etc/shadow, of a FIFO or of a link to /dev/zero
// each exit 1 at once with the file and line named and nothing of a refused file shown.
#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace furlab;

namespace {

// A copy of the shader folder with shell.frag's include of coat.glsl preceded by `line`.
fs::path copy_with_include(const std::string& name, const std::string& line) {
    fs::path dir = test::fresh_dir("shaders-check-" + name);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    std::string text = test::read_all(dir / "shell.frag");
    const size_t at = text.find("#include \"coat.glsl\"");
    EXPECT_NE(at, std::string::npos);
    text.insert(at, line + "\n");
    std::ofstream(dir / "shell.frag", std::ios::trunc) << text;
    return dir;
}

}  // namespace

TEST(CliShaders, NulByteAndFolderAreRejectedAsRenderRejectsThem) {
    fs::path dir = copy_with_include("nul", "");
    std::ofstream(dir / "shell.frag", std::ios::app) << std::string(1, '\0');
    test::CliRun r = test::run_cli({"shaders", "check", dir.string()});
    EXPECT_EQ(r.rc, 1) << r.out << r.err;
    EXPECT_NE((r.out + r.err).find("shell.frag: error: contains a NUL byte"), std::string::npos) << r.out << r.err;

    fs::remove(dir / "shell.frag");
    fs::create_directory(dir / "shell.frag");
    r = test::run_cli({"shaders", "check", dir.string()});
    EXPECT_EQ(r.rc, 1) << r.out << r.err;
    EXPECT_NE((r.out + r.err).find("shell.frag: error: is a directory, not a regular file"), std::string::npos)
        << r.out << r.err;
}

TEST(CliShaders, IncludesOutsideTheFolderOrOfSpecialFilesAreRefused) {
    fs::path dir = copy_with_include("shadow", "#include \"/etc/shadow\"");
    test::CliRun r = test::run_cli({"shaders", "check", dir.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE((r.out + r.err).find("#include \"/etc/shadow\" is refused"), std::string::npos) << r.out << r.err;

    dir = copy_with_include("fifo", "#include \"extra.glsl\"");
    ASSERT_EQ(::mkfifo((dir / "extra.glsl").c_str(), 0600), 0);
    fs::create_symlink("/dev/zero", dir / "zero.glsl");
    r = test::run_cli({"shaders", "check", dir.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE((r.out + r.err).find("extra.glsl: is a FIFO, not a regular file"), std::string::npos) << r.out << r.err;

    dir = copy_with_include("zero", "#include \"zero.glsl\"");
    fs::create_symlink("/dev/zero", dir / "zero.glsl");
    r = test::run_cli({"shaders", "check", dir.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE((r.out + r.err).find("a link that leaves the shader folder"), std::string::npos) << r.out << r.err;
}

TEST(CliShaders, BlockMembersAreJudgedAsTheRendererJudgesThem) {
    // What the renderer refuses at build (uniform_blocks.hpp), `shaders check` refuses
    // too, without GL: glslang's std140 reflection gives the same layout.
    fs::path dir = copy_with_include("blocks", "");
    std::string text = test::read_all(dir / "blocks.glsl");
    const size_t at = text.find("    float u_density;\n");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, std::string("    float u_density;\n").size(), "    int u_density;\n    float u_densty;\n");
    std::ofstream(dir / "blocks.glsl", std::ios::trunc) << text;
    test::CliRun r = test::run_cli({"shaders", "check", dir.string()});
    EXPECT_EQ(r.rc, 1) << r.out << r.err;
    const std::string all = r.out + r.err;
    EXPECT_NE(all.find("blocks.glsl: error: shell: FurCoat member u_densty: furlab writes no value"), std::string::npos)
        << all;
    EXPECT_NE(all.find("FurCoat member u_density: declared as int, furlab writes float"), std::string::npos) << all;
}
