// file_read_test.cpp: the one reader with real special files: a FIFO with no writer,
// /dev/zero behind a symlink, a directory, an oversized file and a NUL byte are each
// refused at once with a message that names the file; a regular file (also through a
// symlink) reads whole.
#include "io/file_read.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace furlab;

namespace {

void write(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

}  // namespace

TEST(FileRead, RegularFileAndSymlinkToOneReadWhole) {
    fs::path dir = test::fresh_dir("read-regular");
    write(dir / "a.glsl", std::string("vec3 x;\n") + std::string(100000, 'y'));
    fs::create_symlink(dir / "a.glsl", dir / "link.glsl");
    std::string error;
    auto a = read_text(dir / "a.glsl", kMaxShaderBytes, error);
    ASSERT_TRUE(a) << error;
    EXPECT_EQ(a->size(), 8u + 100000u);
    auto b = read_text(dir / "link.glsl", kMaxShaderBytes, error);
    ASSERT_TRUE(b) << error;
    EXPECT_EQ(*a, *b);
}

TEST(FileRead, FifoWithNoWriterIsRefusedWithoutWaiting) {
    fs::path dir = test::fresh_dir("read-fifo");
    ASSERT_EQ(::mkfifo((dir / "extra.glsl").c_str(), 0600), 0);
    std::string error;
    EXPECT_FALSE(read_file(dir / "extra.glsl", kMaxShaderBytes, error));
    EXPECT_NE(error.find((dir / "extra.glsl").string()), std::string::npos) << error;
    EXPECT_NE(error.find("a FIFO, not a regular file"), std::string::npos) << error;
    EXPECT_EQ(special_file_kind(dir / "extra.glsl"), "a FIFO");
}

TEST(FileRead, DeviceBehindASymlinkIsRefused) {
    fs::path dir = test::fresh_dir("read-device");
    fs::create_symlink("/dev/zero", dir / "zero.glsl");
    std::string error;
    EXPECT_FALSE(read_file(dir / "zero.glsl", kMaxShaderBytes, error));
    EXPECT_NE(error.find("zero.glsl: is a device, not a regular file"), std::string::npos) << error;
}

TEST(FileRead, DirectoryMissingFileAndOversizedFileSayWhat) {
    fs::path dir = test::fresh_dir("read-kinds");
    fs::create_directory(dir / "preset.json");
    write(dir / "big.json", std::string(2000, '{'));
    std::string error;
    EXPECT_FALSE(read_file(dir / "preset.json", kMaxPresetBytes, error));
    EXPECT_NE(error.find("preset.json: is a directory"), std::string::npos) << error;
    EXPECT_FALSE(read_file(dir / "nope.json", kMaxPresetBytes, error));
    EXPECT_NE(error.find("nope.json: cannot open (No such file or directory)"), std::string::npos) << error;
    EXPECT_FALSE(read_file(dir / "big.json", 1000, error));
    EXPECT_NE(error.find("big.json: too large (2000 bytes, at most 1000)"), std::string::npos) << error;
    EXPECT_TRUE(read_file(dir / "big.json", 2000, error)) << "exactly the cap is allowed";
}

TEST(FileRead, TextWithANulByteIsRefusedWithItsOffset) {
    fs::path dir = test::fresh_dir("read-nul");
    write(dir / "shell.frag", std::string("#version 330 core\n\0void main(){}\n", 34));
    std::string error;
    EXPECT_TRUE(read_file(dir / "shell.frag", kMaxShaderBytes, error)) << "bytes may hold NULs";
    EXPECT_FALSE(read_text(dir / "shell.frag", kMaxShaderBytes, error));
    EXPECT_NE(error.find("shell.frag: contains a NUL byte (at byte 18)"), std::string::npos) << error;
}
