// cli_options_test.cpp: the command line's options and its files, without GL (issue
// #18): "--opt=value" means "--opt value" for every option or is a usage error;
// presets that are FIFOs, directories, hostile or unsaveable get one clear message;
// no command writes its output over an input or into a directory named by --out.
// Every case here fails before a GL context would be opened.
#include "app/cli/cli_args.hpp"
#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

fs::path write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

const char* kPresetHead = "{\"format\": \"furlab-preset\", \"version\": 1";

}  // namespace

TEST(CliOptions, PresetWithEqualsIsLoaded) {
    const fs::path dir = test::fresh_dir("cli-preset-eq");
    // Before the fix "--preset=FILE" was ignored; a preset that does not load shows it is read.
    const fs::path bad = write(dir / "bad.json", std::string(kPresetHead) + ", \"params\": {\"shells\": \"x\"}}");
    for (const char* cmd : {"render", "bench"}) {
        test::CliRun r = test::run_cli({cmd, "--preset=" + bad.string(), "--out", (dir / "o.png").string()});
        if (std::string(cmd) == "bench") r = test::run_cli({cmd, "--preset=" + bad.string()});
        EXPECT_EQ(r.rc, 1) << cmd << r.err;
        EXPECT_TRUE(contains(r.err, "/params/shells: expected an integer")) << cmd << r.err;
    }
    test::CliRun r = test::run_cli({"render", "--preset=", "--out", (dir / "o.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.err, "--preset: expected a file name")) << r.err;
}

TEST(CliOptions, EveryValueOptionAcceptsEquals) {
    const std::string out = "--out=" + (test::fresh_dir("cli-eq") / "o.png").string();
    // A bad value in the "=" form gets the option's own message, so the option was read.
    struct Case { const char* arg; const char* message; };
    for (Case c : {Case{"--set=shells=1000", "shells: expected an integer in 1..256, got '1000'"},
                   Case{"--model=", "--model: expected sphere, teapot or a mesh file's path"},
                   Case{"--size=0x0", "--size: expected WIDTHxHEIGHT"},
                   Case{"--time=soon", "--time: expected a number of seconds"},
                   Case{"--view=1", "--view: expected YAW,PITCH"}}) {
        test::CliRun r = test::run_cli({"render", c.arg, out});
        EXPECT_EQ(r.rc, 1) << c.arg << ": " << r.err;
        EXPECT_TRUE(contains(r.err, c.message)) << c.arg << ": " << r.err;
    }
    test::CliRun r = test::run_cli({"bench", "--frames=0"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.err, "--frames: expected an integer in 1..100000")) << r.err;
    r = test::run_cli({"render", "--out="});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.err, "--out: expected a file name")) << r.err;
}

TEST(CliOptions, FlagsGivenAValueAreUsageErrors) {
    for (std::vector<std::string> args : {std::vector<std::string>{"bench", "--json=false"},
                                          {"bench", "--reload=1"},
                                          {"params", "--json=1"},
                                          {"params", "--markdown=yes"},
                                          {"render", "--help=1"},
                                          {"preset", "check", "--strict=1", "x.json"},
                                          {"shaders", "check", "--json"}}) {
        test::CliRun r = test::run_cli(args);
        EXPECT_EQ(r.rc, 2) << args[1] << ": " << r.err;
        EXPECT_FALSE(r.err.empty()) << args[1];
    }
    test::CliRun r = test::run_cli({"shaders", "check", "--help"});
    EXPECT_EQ(r.rc, 0);
    EXPECT_TRUE(contains(r.out, "usage: furlab shaders check")) << r.out;
}

TEST(CliOptions, OutThatIsADirectoryIsNamed) {
    const fs::path dir = test::fresh_dir("cli-outdir");
    for (const std::string& form : {std::string("--out"), std::string("--out=")}) {
        std::vector<std::string> args = {"render"};
        if (form == "--out") {
            args.push_back("--out");
            args.push_back(dir.string());
        } else {
            args.push_back("--out=" + dir.string());
        }
        test::CliRun r = test::run_cli(args);
        EXPECT_EQ(r.rc, 1) << r.err;
        EXPECT_TRUE(contains(r.err, "--out: " + dir.string() + " is a directory")) << r.err;
        EXPECT_FALSE(contains(r.err, "rename")) << r.err;
    }
}

TEST(CliOptions, OutNeverOverwritesThePreset) {
    const fs::path dir = test::fresh_dir("cli-out-preset");
    const std::string text = std::string(kPresetHead) + "}";
    const fs::path preset = write(dir / "look.json", text);
    test::CliRun r = test::run_cli({"render", "--preset", preset.string(), "--out", (dir / "." / "look.json").string()});
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "is the --preset file")) << r.err;
    EXPECT_EQ(test::read_all(preset), text);
}

TEST(CliOptions, ThumbnailNeverOverwritesAnInput) {
    const fs::path dir = test::fresh_dir("cli-thumb");
    const std::string text = std::string(kPresetHead) + "}";
    const fs::path fox = write(dir / "fox.png", text);
    test::CliRun r = test::run_cli({"preset", "thumbnail", fox.string()});
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "is the preset itself")) << r.err;
    EXPECT_EQ(test::read_all(fox), text) << "the preset must be untouched";

    // a.json's thumbnail would be a.png, which is an input too.
    const fs::path a_json = write(dir / "a.json", text), a_png = write(dir / "a.png", text);
    r = test::run_cli({"preset", "thumbnail", a_json.string(), a_png.string()});
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "is the input " + a_png.string())) << r.err;
    EXPECT_EQ(test::read_all(a_png), text);
}

TEST(CliOptions, PresetThatIsAFifoOrADirectory) {
    const fs::path dir = test::fresh_dir("cli-special");
    const fs::path fifo = dir / "fifo.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Before the fix this waited for a writer forever.
    test::CliRun r = test::run_cli({"preset", "check", fifo.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.out, fifo.string() + ": is a FIFO, not a regular file")) << r.out;
    r = test::run_cli({"render", "--preset=" + fifo.string(), "--out", (dir / "o.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.err, "is a FIFO, not a regular file")) << r.err;

    const fs::path folder = dir / "folder.json";
    fs::create_directory(folder);
    r = test::run_cli({"preset", "check", folder.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.out, folder.string() + ": is a directory, not a regular file")) << r.out;
    EXPECT_FALSE(contains(r.out, "empty file")) << r.out;
}

TEST(CliOptions, HostileCheckCapsItsWarnings) {
    // 100,000 unknown keys (about 800 KB, under the 1 MiB cap): once quadratic (9.7 s),
    // now linear, and the output is 20 warnings and a count, not 100,000 lines. Keys
    // are three letters from 62 after "key0".."key19", the first twenty.
    const fs::path dir = test::fresh_dir("cli-hostile");
    const std::string digits = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
    std::string text = std::string(kPresetHead) + ", \"params\": {";
    for (int i = 0; i < 100000; ++i) {
        std::string key = i < 20 ? "key" + std::to_string(i)
                                 : std::string{digits[i % 62], digits[i / 62 % 62], digits[i / 3844 % 62]};
        text += (i ? ",\"" : "\"") + key + "\":1";
    }
    text += "}}";
    ASSERT_LT(text.size(), size_t{1} << 20);
    const fs::path file = write(dir / "hostile.json", text);
    test::CliRun r = test::run_cli({"preset", "check", file.string()});
    EXPECT_EQ(r.rc, 0) << r.out;  // warnings only
    EXPECT_TRUE(contains(r.out, file.string() + ": /params/key0: unknown parameter")) << r.out.substr(0, 400);
    EXPECT_TRUE(contains(r.out, "/params/key19: unknown parameter")) << r.out.substr(0, 2000);
    size_t unknown = 0;
    for (size_t at = r.out.find("unknown parameter"); at != std::string::npos; at = r.out.find("unknown parameter", at + 1))
        ++unknown;
    EXPECT_EQ(unknown, 20u);
    EXPECT_TRUE(contains(r.out, file.string() + ": and 99980 more warnings")) << r.out.substr(r.out.size() - 200);
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 21) << r.out.substr(0, 2000);
    r = test::run_cli({"preset", "check", "--strict", file.string()});
    EXPECT_EQ(r.rc, 1);
}

TEST(CliOptions, UnsaveableFloatIsRefusedOnCheck) {
    const fs::path dir = test::fresh_dir("cli-float");
    const fs::path file =
        write(dir / "big.json", std::string(kPresetHead) + ", \"shader_params\": {\"u_gain\": 3.5e38}}");
    test::CliRun r = test::run_cli({"preset", "check", file.string()});
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "/shader_params/u_gain: 3.5e+38 is beyond the range of a float")) << r.out;
}

// The editor's own options take "--edit=x" as the shared ones do, and its usage
// errors point at its help, `furlab --help-editor` (there is no `furlab editor`).
TEST(CliOptions, TheEditorsOptionsTakeEitherFormAndPointAtItsHelp) {
    test::CliRun r = test::run_cli({"--edit="});
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(contains(r.err, "option '--edit' needs a file name")) << r.err;
    r = test::run_cli({"--screenshot"});
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(contains(r.err, "option '--screenshot' needs a file name")) << r.err;
    r = test::run_cli({"--edit=lighting.glsl", "--bogus"});
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(contains(r.err, "unknown option '--bogus'; see 'furlab --help-editor'")) << r.err;
    r = test::run_cli({"--help-editor"});
    EXPECT_TRUE(contains(r.out, "--model sphere|teapot|FILE")) << r.out;
}
