// cli_test.cpp: the command line without GL: exit codes and messages for bad keys,
// values, sizes, options and commands; `params` output; the real binary's exit codes;
// `model --out`'s UV layout, at the map's size.
#include "app/cli/commands.hpp"
#include "tests/cli_runner.hpp"
#include "params/fur_params.hpp"
#include "assets/image_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace furlab;

namespace {


bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(Cli, UnknownKeyIsBadInputWithSuggestion) {
    test::CliRun r = test::run_cli({"render", "--set", "shell=10", "--out", "/tmp/never.png"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.err, "unknown parameter 'shell' (did you mean 'shells'?)")) << r.err;
}

TEST(Cli, ValueOutOfRangeNamesRange) {
    test::CliRun r = test::run_cli({"render", "--set", "shells=1000", "--out", "/tmp/never.png"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.err, "shells: expected an integer in 1..256, got '1000'")) << r.err;
    r = test::run_cli({"bench", "--set", "frequency=abc"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.err, "frequency: expected a number in 10..2000, got 'abc'")) << r.err;
}

TEST(Cli, BadSizeTimeFramesModel) {
    for (const char* s : {"0x480", "640x", "640", "axb", "100000x10", "-5x5"}) {
        test::CliRun r = test::run_cli({"render", "--size", s, "--out", "/tmp/never.png"});
        EXPECT_EQ(r.rc, 1) << s;
        EXPECT_TRUE(contains(r.err, "--size: expected WIDTHxHEIGHT")) << r.err;
    }
    EXPECT_EQ(test::run_cli({"render", "--time", "soon", "--out", "x.png"}).rc, 1);
    EXPECT_EQ(test::run_cli({"render", "--time", "inf", "--out", "x.png"}).rc, 1);
    EXPECT_EQ(test::run_cli({"bench", "--frames", "0"}).rc, 1);
    for (const char* v : {"30", "30,", ",10", "a,b", "10,90", "10,-95", "inf,0", "1,2,0", "1,2,-3", "1,2,3,4", "1,2,nan"}) {
        test::CliRun rv = test::run_cli({"render", "--view", v, "--out", "x.png"});
        EXPECT_EQ(rv.rc, 1) << v;
        EXPECT_TRUE(contains(rv.err, "--view: expected YAW,PITCH[,DISTANCE] in degrees")) << rv.err;
    }
    for (const char* v : {"1,2", "1,2,3,4", "a,0,0", "0,0,1e5", "0,,0"}) {
        test::CliRun rv = test::run_cli({"render", "--target", v, "--out", "x.png"});
        EXPECT_EQ(rv.rc, 1) << v;
        EXPECT_TRUE(contains(rv.err, "--target: expected X,Y,Z")) << rv.err;
    }
    test::CliRun r = test::run_cli({"render", "--model", "", "--out", "x.png"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.err, "--model: expected sphere, teapot or a mesh file's path, got ''")) << r.err;
}

TEST(Cli, UsageErrors) {
    EXPECT_EQ(test::run_cli({"render", "--frobnicate"}).rc, 2);
    EXPECT_EQ(test::run_cli({"render", "--out"}).rc, 2);
    test::CliRun r = test::run_cli({"render"});
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(contains(r.err, "--out FILE.png is required")) << r.err;
    EXPECT_EQ(test::run_cli({"params", "--size", "3x3"}).rc, 2);  // params takes no size
    r = test::run_cli({"paint"});
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(contains(r.err, "unknown command 'paint'"));
}

TEST(Cli, HelpOnEveryCommand) {
    for (const char* cmd : {"render", "bench", "params"}) {
        test::CliRun r = test::run_cli({cmd, "--help"});
        EXPECT_EQ(r.rc, 0) << cmd;
        EXPECT_TRUE(contains(r.out, std::string("usage: furlab ") + cmd)) << r.out;
    }
    EXPECT_EQ(test::run_cli({"--help"}).rc, 0);
}

// The top-level help points at --help-editor: it prints the editor's help (the same
// as 'furlab --model sphere --help' would), opening no window.
TEST(Cli, HelpEditorPrintsTheEditorsOptions) {
    test::CliRun top = test::run_cli({"--help"});
    ASSERT_TRUE(contains(top.out, "--help-editor")) << top.out;
    test::CliRun r = test::run_cli({"--help-editor"});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(contains(r.out, "usage: furlab [--model sphere|teapot|FILE]")) << r.out;
    EXPECT_TRUE(contains(r.out, "--screenshot FILE")) << r.out;
    EXPECT_TRUE(contains(r.out, "--test-events")) << r.out;
    EXPECT_EQ(r.out, test::run_cli({"--model", "sphere", "--help"}).out);
}

TEST(Cli, ParamsJsonListsTheWholeTable) {
    test::CliRun r = test::run_cli({"params", "--json"});
    ASSERT_EQ(r.rc, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.is_array());
    ASSERT_EQ(j.size(), fields().size());
    for (size_t i = 0; i < j.size(); ++i) {
        EXPECT_EQ(j[i]["key"], std::string(fields()[i].key));
        for (const char* k : {"key", "type", "min", "max", "default", "group", "description"})
            EXPECT_TRUE(j[i].contains(k)) << k;
    }
    EXPECT_EQ(j[0]["key"], "shells");
    EXPECT_EQ(j[0]["default"], 30);
    EXPECT_EQ(j[0]["type"], "integer");
}

TEST(Cli, ParamsTextHasEveryKey) {
    test::CliRun r = test::run_cli({"params"});
    ASSERT_EQ(r.rc, 0);
    for (const FieldInfo& f : fields()) EXPECT_TRUE(contains(r.out, std::string(f.key))) << f.key;
}

TEST(Cli, RealBinaryExitCodes) {
    auto status = [](const std::string& args) {
        std::string cmd = std::string(FURLAB_TEST_BINARY) + " " + args + " >/dev/null 2>&1";
        int s = std::system(cmd.c_str());
        return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
    };
    EXPECT_EQ(status("--help"), 0);
    EXPECT_EQ(status("params --json"), 0);
    EXPECT_EQ(status("render --set nope=1 --out /tmp/x.png"), 1);
    EXPECT_EQ(status("render --bogus"), 2);
    EXPECT_EQ(status("nothing"), 2);
}

TEST(Cli, NoGlContextIsOneClearLine) {
    // Pointing glvnd at no EGL vendor makes every platform fail, as on a machine with
    // no EGL driver installed.
    std::string log = ::testing::TempDir() + "furlab-noegl.txt";
    std::string cmd = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json " + std::string(FURLAB_TEST_BINARY) +
                      " render --size 8x8 --out /tmp/furlab-noegl.png 2>" + log;
    int s = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(s));
    EXPECT_EQ(WEXITSTATUS(s), 1);
    std::ifstream in(log);
    std::string all((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(all.find("no headless OpenGL 3.3 core context (tried EGL device platform"), std::string::npos) << all;
    EXPECT_NE(all.find("EGL surfaceless platform"), std::string::npos) << all;
}

TEST(Cli, ShadersCheckWithGlslang) {
    test::CliRun r = test::run_cli({"shaders", "check", FURLAB_TEST_SHADER_DIR});
    EXPECT_EQ(r.rc, 0) << r.out;
    EXPECT_NE(r.out.find("all shaders compile"), std::string::npos) << r.out;
    // A broken include is reported at its own file and line, once.
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("furlab-check-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir);
    std::ofstream(dir / "lighting.glsl", std::ios::app) << "\nvoid broken() { undeclared_thing = 1.0; }\n";
    r = test::run_cli({"shaders", "check", dir.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.out.find((dir / "lighting.glsl").string() + ":"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("undeclared_thing"), std::string::npos) << r.out;
    EXPECT_EQ(test::run_cli({"shaders", "check", "/no/such/dir"}).rc, 1);
    EXPECT_EQ(test::run_cli({"shaders"}).rc, 2);
    fs::remove_all(dir);
}

TEST(Cli, ShadersCheckReportsHostileNamesAndExitsOne) {
    // A 40,000-character include name (once a regex stack overflow: SIGSEGV) and a
    // folder named like "file:line: " with a missing include (once an uncaught
    // std::out_of_range from stoi: abort), through the real binary: exit 1 and a
    // message at the #include line.
    namespace fs = std::filesystem;
    const fs::path root = fs::temp_directory_path() / ("furlab-hostile-" + std::to_string(::getpid()));
    fs::remove_all(root);
    auto prepare = [&](const fs::path& dir, const std::string& include) {
        fs::create_directories(dir);
        fs::copy(FURLAB_TEST_SHADER_DIR, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
        std::ifstream in(dir / "shell.frag");
        std::string text((std::istreambuf_iterator<char>(in)), {});
        const size_t at = text.find("#include \"coat.glsl\"");
        text.replace(at, 0, "#include \"" + include + "\"\n");
        std::ofstream(dir / "shell.frag", std::ios::trunc) << text;
        return 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    };
    const fs::path long_name = root / "long", odd_name = root / "s:99999999999: x";
    const long line = prepare(long_name, std::string(40000, 'a'));
    EXPECT_EQ(prepare(odd_name, "missing.glsl"), line);
    for (const fs::path& dir : {long_name, odd_name}) {
        const fs::path log = root / "out.txt";
        const std::string cmd = std::string("'") + FURLAB_TEST_BINARY + "' shaders check '" + dir.string() + "' > '" +
                                log.string() + "' 2>&1";
        const int s = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(s)) << dir;
        EXPECT_EQ(WEXITSTATUS(s), 1) << dir;
        std::ifstream in(log);
        const std::string out((std::istreambuf_iterator<char>(in)), {});
        EXPECT_TRUE(contains(out, (dir / "shell.frag").string() + ":" + std::to_string(line) + ": error: in this include: ")) << out.substr(0, 2000);
        EXPECT_LT(out.size(), 20000u) << "the 40,000-character name is clipped";
    }
    test::CliRun r = test::run_cli({"shaders", "check", odd_name.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.out, "missing.glsl: cannot open")) << r.out;
    fs::remove_all(root);
}

TEST(Cli, ModelOutWritesTheUvLayoutAtTheMapsSize) {
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "furlab-uv-layout";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    Image map;
    map.width = 96;
    map.height = 48;
    map.rgba.assign(96 * 48 * 4, 255);
    std::string err;
    ASSERT_TRUE(write_png((dir / "colour.png").string(), map, err)) << err;
    const std::string out = (dir / "layout.png").string();
    test::CliRun r = test::run_cli({"model", "sphere", "--set", "color_map=" + (dir / "colour.png").string(), "--out", out});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "wrote " + out + " (96x48, the size of colour.png)")) << r.out;
    std::optional<Image> img = read_png(out, err);
    ASSERT_TRUE(img) << err;
    EXPECT_EQ(img->width, 96);
    EXPECT_EQ(img->height, 48);
    r = test::run_cli({"model", "sphere", "--out", out, "--size", "40x20"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(read_png(out, err)->width, 40);
    // A folder that is not there: a clear line, exit 1.
    r = test::run_cli({"model", "sphere", "--out", (dir / "no" / "such" / "layout.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(contains(r.err, "layout.png")) << r.err;
    std::filesystem::remove_all(dir);
}
