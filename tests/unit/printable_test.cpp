// printable_test.cpp: names from outside printed safely: printable() escapes every
// control byte (ESC, BEL, the rest below 0x20, and DEL) as \xHH and keeps everything
// else, UTF-8 included; the one reader's messages and `furlab preset check` escape the
// file names and the paths inside presets they print, so a preset called
// "cat<ESC>]0;owned<BEL>.json" cannot retitle, recolour or ring the terminal.
#include "io/file_read.hpp"
#include "io/printable.hpp"
#include "presets/preset.hpp"
#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {
// Whether `s` holds a byte a terminal would act on.
bool has_control(const std::string& s) {
    return std::any_of(s.begin(), s.end(), [](char c) {
        const auto b = static_cast<unsigned char>(c);
        return b < 0x20 || b == 0x7f;
    });
}
// Lines without their newline, so that the newline ending each line is not counted.
bool has_control_in_lines(const std::string& s) {
    std::string without = s;
    without.erase(std::remove(without.begin(), without.end(), '\n'), without.end());
    return has_control(without);
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(Printable, EscapesControlBytesAndKeepsTheRest) {
    EXPECT_EQ(printable("cat.json"), "cat.json");
    EXPECT_EQ(printable(""), "");
    EXPECT_EQ(printable("a\x1b[31mred\x07"), "a\\x1b[31mred\\x07");
    EXPECT_EQ(printable("line\nnext\ttab\r"), "line\\x0anext\\x09tab\\x0d");
    EXPECT_EQ(printable("del\x7f"), "del\\x7f");
    EXPECT_EQ(printable("\x1f"), "\\x1f");
    EXPECT_EQ(printable(" ~"), " ~");  // the printable ends of ASCII stay
    EXPECT_EQ(printable(std::string_view("nul\0end", 7)), "nul\\x00end");
    // UTF-8 as it is: "Fuchs-Öl", a cat, and a lone continuation byte (not a control byte).
    EXPECT_EQ(printable("Fuchs-\xC3\x96l \xE7\x8C\xAB \x80\xff"), "Fuchs-\xC3\x96l \xE7\x8C\xAB \x80\xff");
    // Escaping twice is escaping once: messages made of escaped parts can be escaped
    // again where printed.
    const std::string once = printable("a\x1b\\x07b\x07");
    EXPECT_EQ(once, "a\\x1b\\x07b\\x07");
    EXPECT_EQ(printable(once), once);
    for (int b = 0; b < 256; ++b) {
        const std::string one(1, static_cast<char>(b));
        EXPECT_FALSE(has_control(printable(one))) << b;
        EXPECT_EQ(printable(one).size(), (b < 0x20 || b == 0x7f) ? 4u : 1u) << b;
    }
}

TEST(Printable, TheReaderNamesAFileEscaped) {
    const fs::path dir = test::fresh_dir("printable-read");
    std::string error;
    EXPECT_FALSE(read_file(dir / "no\x1b[2Jsuch\x07.json", 100, error));
    EXPECT_FALSE(has_control(error)) << error;
    EXPECT_TRUE(contains(error, "no\\x1b[2Jsuch\\x07.json: cannot open")) << error;
    fs::remove_all(dir);
}

TEST(Printable, PresetCheckEscapesFileNamesAndPathsInThePreset) {
    const fs::path dir = test::fresh_dir("printable-check");
    const std::string head = R"({"format": "furlab-preset", "version": 1)";
    // A good preset whose file name holds ESC and BEL (an OSC title sequence).
    const fs::path good = dir / "cat\x1b]0;owned\x07.json";
    std::ofstream(good) << head << "}";
    test::CliRun r = test::run_cli({"preset", "check", good.string()});
    EXPECT_EQ(r.rc, 0) << r.out;
    EXPECT_FALSE(has_control_in_lines(r.out)) << printable(r.out);
    EXPECT_TRUE(contains(r.out, "cat\\x1b]0;owned\\x07.json: ok")) << printable(r.out);

    // Warnings and errors name the file escaped too.
    const fs::path bad = dir / "bad\x1b[31m\x07.json";
    std::ofstream(bad) << head << R"(, "params": {"shells": "x", "furr": 1}})";
    r = test::run_cli({"preset", "check", bad.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_FALSE(has_control_in_lines(r.out)) << printable(r.out);
    EXPECT_TRUE(contains(r.out, "bad\\x1b[31m\\x07.json: /params/shells: expected an integer")) << printable(r.out);
    EXPECT_TRUE(contains(r.out, "bad\\x1b[31m\\x07.json: /params/furr: unknown parameter")) << printable(r.out);

    // A missing model file the preset names, its name holding ESC and BEL.
    const fs::path named = dir / "named.json";
    std::ofstream(named) << head << R"(, "params": {"model": "fox\u001b[8m\u0007.obj"}})";
    r = test::run_cli({"preset", "check", named.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_FALSE(has_control_in_lines(r.out)) << printable(r.out);
    EXPECT_TRUE(contains(r.out, "fox\\x1b[8m\\x07.obj: no such file")) << printable(r.out);

    // A file that cannot be read at all: the reader's own message.
    r = test::run_cli({"preset", "check", (dir / "gone\x1b\x07.json").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_FALSE(has_control_in_lines(r.out)) << printable(r.out);
    EXPECT_TRUE(contains(r.out, "gone\\x1b\\x07.json: cannot open")) << printable(r.out);
    fs::remove_all(dir);
}

TEST(Printable, PresetLoadMessagesNameTheFileEscaped) {
    const fs::path dir = test::fresh_dir("printable-load");
    const fs::path file = dir / "x\x1b\x07.json";
    std::ofstream(file) << R"({"format": "furlab-preset", "version": 1, "params": {"shells": 9999}})";
    PresetLoad l = load_preset_file(file.string());
    ASSERT_TRUE(l.ok);
    ASSERT_FALSE(l.warnings.empty());
    EXPECT_EQ(l.warnings[0].rfind(printable(file.string()) + ": /params/shells:", 0), 0u) << printable(l.warnings[0]);
    // The render command's --preset prints the loader's warnings: escaped too.
    test::CliRun r = test::run_cli({"render", "--preset", file.string(), "--size", "0x0", "--out", "o.png"});
    EXPECT_FALSE(has_control_in_lines(r.err)) << printable(r.err);
    EXPECT_TRUE(contains(r.err, "x\\x1b\\x07.json: /params/shells")) << printable(r.err);
    fs::remove_all(dir);
}
