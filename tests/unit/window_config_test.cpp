// window_config_test.cpp: window.json without GL or a window: a size saved is the
// size loaded; a missing file is the default silently; every kind of unusable file
// (not JSON, not an object, wrongly typed values, a FIFO, a folder, a huge file) is
// the default with exactly one warning naming the file, and never blocks or aborts.
#include "app/editor/window_config.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <sys/stat.h>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

size_t lines(const std::string& s) {
    size_t n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

// Loads `file`; expects the default size and one warning that names the file.
void expect_default_with_one_warning(const fs::path& file, const std::string& why) {
    std::ostringstream warn;
    EXPECT_EQ(load_window_config(file, warn), WindowConfig{}) << why;
    EXPECT_EQ(lines(warn.str()), 1u) << why << ": " << warn.str();
    EXPECT_NE(warn.str().find(file.string()), std::string::npos) << why << ": " << warn.str();
}

}  // namespace

TEST(WindowConfig, SavedSizeLoadsBackAndLeavesNoTemporary) {
    const fs::path dir = test::fresh_dir("window-config");
    std::string e;
    ASSERT_TRUE(save_window_config(dir / "window.json", {1000, 700}, e)) << e;
    std::ostringstream warn;
    EXPECT_EQ(load_window_config(dir / "window.json", warn), (WindowConfig{1000, 700}));
    EXPECT_EQ(warn.str(), "");
    ASSERT_TRUE(save_window_config(dir / "window.json", {640, 480}, e)) << e;  // over the old one
    EXPECT_EQ(load_window_config(dir / "window.json", warn), (WindowConfig{640, 480}));
    for (const auto& f : fs::directory_iterator(dir)) EXPECT_EQ(f.path().filename(), "window.json");
    EXPECT_FALSE(save_window_config(dir / "no-such-folder" / "window.json", {640, 480}, e));
    EXPECT_NE(e.find("no-such-folder"), std::string::npos) << e;
    fs::remove_all(dir);
}

TEST(WindowConfig, MissingFileIsTheDefaultSilently) {
    const fs::path dir = test::fresh_dir("window-config-missing");
    std::ostringstream warn;
    EXPECT_EQ(load_window_config(dir / "window.json", warn), WindowConfig{});
    fs::create_symlink(dir / "gone.json", dir / "dangling.json");
    EXPECT_EQ(load_window_config(dir / "dangling.json", warn), WindowConfig{});
    EXPECT_EQ(warn.str(), "");
    fs::remove_all(dir);
}

TEST(WindowConfig, SizesAreClampedAndMissingKeysKeepTheirDefault) {
    const fs::path dir = test::fresh_dir("window-config-clamp");
    std::ostringstream warn;
    std::ofstream(dir / "w.json") << R"({"width": 10, "height": 100000})";
    EXPECT_EQ(load_window_config(dir / "w.json", warn), (WindowConfig{320, 8192}));
    std::ofstream(dir / "w.json", std::ios::trunc) << R"({"height": 600.4, "other": "kept aside"})";
    EXPECT_EQ(load_window_config(dir / "w.json", warn), (WindowConfig{1280, 600}));
    std::ofstream(dir / "w.json", std::ios::trunc) << R"({"width": -1e300})";
    EXPECT_EQ(load_window_config(dir / "w.json", warn), (WindowConfig{320, 800}));
    EXPECT_EQ(warn.str(), "");
    fs::remove_all(dir);
}

TEST(WindowConfig, UnusableContentIsTheDefaultWithOneWarning) {
    const fs::path dir = test::fresh_dir("window-config-bad");
    const fs::path f = dir / "window.json";
    for (const char* text : {"{\"width\":\"huge\"}", "{\"width\":1000,\"height\":[1]}", "{\"height\":null}",
                             "null", "[1280, 800]", "42", "{\"width\": 1000", "", "\xff\xfe garbage",
                             "{\"width\":true}"}) {
        std::ofstream(f, std::ios::trunc) << text;
        expect_default_with_one_warning(f, text);
    }
    fs::remove_all(dir);
}

TEST(WindowConfig, FifoFolderAndHugeFileAreNotReadAsConfig) {
    const fs::path dir = test::fresh_dir("window-config-kind");
    // A FIFO with no writer: opening it for reading the ordinary way would block forever.
    ASSERT_EQ(::mkfifo((dir / "fifo.json").c_str(), 0644), 0);
    expect_default_with_one_warning(dir / "fifo.json", "a FIFO");
    fs::create_symlink(dir / "fifo.json", dir / "link-to-fifo.json");
    expect_default_with_one_warning(dir / "link-to-fifo.json", "a link to a FIFO");
    fs::create_directory(dir / "folder.json");
    expect_default_with_one_warning(dir / "folder.json", "a folder");
    {
        std::ofstream big(dir / "big.json");
        big << "{\"width\": 1000, \"pad\": \"" << std::string(kMaxWindowConfigBytes, 'x') << "\"}";
    }
    expect_default_with_one_warning(dir / "big.json", "a file over the size cap");
    fs::remove_all(dir);
}
