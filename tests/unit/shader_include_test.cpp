// shader_include_test.cpp: includes stay inside the shader folder. An absolute name,
// a climb out through "..", and a symlink that leads out (to /etc/passwd, to
// /dev/zero) are refused with a message that names the include and shows nothing of
// the file; a FIFO inside the folder is refused by the reader without waiting;
// subfolders and a ".." that stays inside still work.
#include "renderer/shader_source.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace furlab;

namespace {

fs::path folder_with(const std::string& name, const std::string& include_line) {
    fs::path dir = test::fresh_dir("include-" + name);
    std::ofstream(dir / "shell.frag") << "#version 330 core\n" << include_line << "\nvoid main() {}\n";
    return dir;
}

std::string load_error(const fs::path& dir) {
    std::string error;
    auto src = load_shader_source(dir / "shell.frag", error);
    EXPECT_FALSE(src) << "loaded: " << (src ? src->text : "");
    return error;
}

}  // namespace

TEST(ShaderInclude, AbsoluteAndClimbingNamesAreRefusedWithoutReadingThem) {
    for (const std::string name : {"/etc/passwd", "/etc/shadow", "../../../../etc/hostname", "sub/../../x.glsl"}) {
        fs::path dir = folder_with("outside", "#include \"" + name + "\"");
        const std::string e = load_error(dir);
        EXPECT_NE(e.find("shell.frag:2: #include \"" + name + "\" is refused"), std::string::npos) << e;
        EXPECT_NE(e.find("includes are files of the shader folder"), std::string::npos) << e;
        EXPECT_EQ(e.find("root:"), std::string::npos) << "the content of a refused file shows: " << e;
    }
}

TEST(ShaderInclude, SymlinksThatLeadOutAreRefusedAndAFifoIsNotWaitedOn) {
    fs::path dir = folder_with("links", "#include \"passwd.glsl\"");
    fs::create_symlink("/etc/passwd", dir / "passwd.glsl");
    std::string e = load_error(dir);
    EXPECT_NE(e.find("a link that leaves the shader folder"), std::string::npos) << e;
    EXPECT_EQ(e.find("root:"), std::string::npos) << e;

    dir = folder_with("zero", "#include \"zero.glsl\"");
    fs::create_symlink("/dev/zero", dir / "zero.glsl");
    e = load_error(dir);
    EXPECT_NE(e.find("a link that leaves the shader folder"), std::string::npos) << e;

    dir = folder_with("fifo", "#include \"extra.glsl\"");
    ASSERT_EQ(::mkfifo((dir / "extra.glsl").c_str(), 0600), 0);
    e = load_error(dir);
    EXPECT_NE(e.find("extra.glsl: is a FIFO, not a regular file"), std::string::npos) << e;
}

TEST(ShaderInclude, SubfoldersAndInnerLinksStillWork) {
    fs::path dir = folder_with("inside", "#include \"lib/a.glsl\"\n#include \"lib/../b.glsl\"\n#include \"c.glsl\"");
    fs::create_directory(dir / "lib");
    std::ofstream(dir / "lib" / "a.glsl") << "float a;\n";
    std::ofstream(dir / "b.glsl") << "float b;\n";
    fs::create_symlink(dir / "b.glsl", dir / "c.glsl");
    std::string error;
    auto src = load_shader_source(dir / "shell.frag", error);
    ASSERT_TRUE(src) << error;
    EXPECT_NE(src->text.find("float a;"), std::string::npos);
    EXPECT_EQ(std::count(src->text.begin(), src->text.end(), 'b'), 2) << src->text;
}
