// cli_render_gltest.cpp: `furlab render` and `furlab bench` end to end, in-process:
// a PNG of the asked size, byte-identical for the same arguments, clear errors for
// unwritable paths and broken shader folders, bench's JSON.
#include "app/cli/commands.hpp"
#include "tests/cli_runner.hpp"
#include "assets/image_io.hpp"
#include "tests/cli_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace furlab;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
fs::path tmp(const std::string& name) {
    return fs::temp_directory_path() / ("furlab-cli-" + std::to_string(::getpid()) + "-" + name);
}
}  // namespace

TEST(CliRender, WritesPngOfRequestedSize) {
    fs::path out = tmp("a.png");
    test::CliRun r = test::run_cli({"render", "--size", "160x120", "--model", "teapot", "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + out.string()), std::string::npos);
    std::string err;
    auto img = read_png(out.string(), err);
    ASSERT_TRUE(img) << err;
    EXPECT_EQ(img->width, 160);
    EXPECT_EQ(img->height, 120);
    // No temporary file is left beside it.
    for (auto& e : fs::directory_iterator(out.parent_path()))
        EXPECT_EQ(e.path().string().find(out.string() + ".tmp"), std::string::npos);
    fs::remove(out);
}

TEST(CliRender, SameArgumentsGiveIdenticalFiles) {
    fs::path a = tmp("same1.png"), b = tmp("same2.png");
    std::vector<std::string> args = {"render", "--size", "200x150", "--set", "frequency=300", "--time", "1.5"};
    auto with = [&](const fs::path& p) {
        auto v = args;
        v.push_back("--out");
        v.push_back(p.string());
        return v;
    };
    ASSERT_EQ(test::run_cli(with(a)).rc, 0);
    ASSERT_EQ(test::run_cli(with(b)).rc, 0);
    EXPECT_EQ(slurp(a), slurp(b));
    EXPECT_GT(slurp(a).size(), 1000u);
    fs::remove(a);
    fs::remove(b);
}

TEST(CliRender, ViewTurnsTheCamera) {
    fs::path a = tmp("view1.png"), b = tmp("view2.png"), c = tmp("view3.png");
    auto render = [](const fs::path& p, const char* view) {
        std::vector<std::string> v = {"render", "--size", "160x120", "--model", "teapot", "--out", p.string()};
        if (view) {
            v.push_back("--view");
            v.push_back(view);
        }
        return test::run_cli(v).rc;
    };
    ASSERT_EQ(render(a, nullptr), 0);
    ASSERT_EQ(render(b, "20.0535,14.3239"), 0);  // the default camera, in degrees
    ASSERT_EQ(render(c, "20,70"), 0);            // from above
    std::string err;
    auto ia = read_png(a.string(), err), ib = read_png(b.string(), err), ic = read_png(c.string(), err);
    ASSERT_TRUE(ia && ib && ic) << err;
    double d_same = 0, d_top = 0;
    for (size_t k = 0; k < ia->rgba.size(); ++k) {
        d_same += std::abs(int(ia->rgba[k]) - int(ib->rgba[k]));
        d_top += std::abs(int(ia->rgba[k]) - int(ic->rgba[k]));
    }
    d_same /= static_cast<double>(ia->rgba.size());
    d_top /= static_cast<double>(ia->rgba.size());
    EXPECT_LT(d_same, 0.5);
    EXPECT_GT(d_top, 5.0);
    for (const fs::path& p : {a, b, c}) fs::remove(p);
}

TEST(CliRender, UnwritablePathIsBadInputNamingIt) {
    test::CliRun r = test::run_cli({"render", "--size", "32x32", "--out", "/nonexistent-dir/x.png"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("/nonexistent-dir/x.png"), std::string::npos) << r.err;
}

TEST(CliRender, BrokenShaderFolderReportsFileAndLine) {
    fs::path dir = tmp("shaders");
    fs::remove_all(dir);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir);
    std::ofstream(dir / "shell.frag") << "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(oops);\n}\n";
    test::CliRun r = test::run_cli({"render", "--shaders", dir.string(), "--out", tmp("never.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find((dir / "shell.frag").string() + ":4: error:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(tmp("never.png")));
    r = test::run_cli({"render", "--shaders", "/no/such/dir", "--out", tmp("never.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("/no/such/dir: shader folder not found"), std::string::npos) << r.err;
    fs::remove_all(dir);
}

TEST(CliRender, ErrorInASharedIncludeIsReportedOnce) {
    // lighting.glsl is included by the shells and the fins: one mistake, one line.
    fs::path dir = tmp("shaders-inc");
    fs::remove_all(dir);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir);
    std::ofstream(dir / "lighting.glsl", std::ios::app) << "\nfloat broken() { return nope; }\n";
    test::CliRun r = test::run_cli({"render", "--shaders", dir.string(), "--out", tmp("never.png").string()});
    EXPECT_EQ(r.rc, 1);
    const std::string where = (dir / "lighting.glsl").string() + ":";
    size_t first = r.err.find(where);
    ASSERT_NE(first, std::string::npos) << r.err;
    std::string line = r.err.substr(first, r.err.find('\n', first) - first);
    EXPECT_NE(line.find("nope"), std::string::npos) << line;
    EXPECT_EQ(r.err.find(line, first + 1), std::string::npos) << "reported twice:\n" << r.err;
    fs::remove_all(dir);
}

TEST(CliBench, JsonHasTheAgreedFields) {
    test::CliRun r = test::run_cli({"bench", "--size", "64x48", "--frames", "3", "--json"});
    ASSERT_EQ(r.rc, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* k : {"fps_median", "frame_ms_median", "frame_ms_p95", "gl_renderer", "width", "height", "shells"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["width"], 64);
    EXPECT_EQ(j["shells"], 30);
    EXPECT_GT(j["fps_median"].get<double>(), 0.0);
    EXPECT_GE(j["frame_ms_p95"].get<double>(), j["frame_ms_median"].get<double>());
}

TEST(CliBench, ReloadLatencyIsSplitIntoItsParts) {
    test::CliRun r = test::run_cli({"bench", "--reload", "--size", "64x48", "--frames", "3", "--json"});
    ASSERT_EQ(r.rc, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* k : {"reload_ms_median", "picked_up_ms", "glslang_ms", "gl_build_ms", "first_frame_ms",
                          "plain_frame_ms", "rounds"})
        ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["rounds"], 3);
    // The watch waits its 5 ms settle after the rename; each part takes some time.
    EXPECT_GE(j["picked_up_ms"].get<double>(), 5.0);
    for (const char* k : {"glslang_ms", "gl_build_ms", "first_frame_ms", "plain_frame_ms"})
        EXPECT_GT(j[k].get<double>(), 0.0) << k;
    // The copy of the shader folder is gone afterwards.
    EXPECT_FALSE(fs::exists(fs::temp_directory_path() / ("furlab-reload-bench-" + std::to_string(::getpid()))));
}

TEST(CliPreset, RenderWithPresetAndSetOnTop) {
    const std::string lib = std::string(FURLAB_TEST_SOURCE_DIR) + "/presets/library/";
    fs::path out = tmp("preset.png");
    test::CliRun r = test::run_cli({"render", "--size", "64x48", "--set", "shells=8", "--preset",
                                    lib + "two-tone-fox.json", "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("8 shells"), std::string::npos) << "--set applies on top of the preset: " << r.out;
    fs::remove(out);
    // A broken preset: exit 1, the message names the file and the JSON path.
    fs::path bad = tmp("bad.json");
    std::ofstream(bad) << R"({"format": "furlab-preset", "version": 1, "params": {"shells": "thirty"}})";
    r = test::run_cli({"render", "--preset", bad.string(), "--out", out.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find(bad.string() + ": /params/shells: expected an integer, got the string \"thirty\""),
              std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    fs::remove(bad);
}

TEST(CliPreset, CheckExitCodesAndStrict) {
    const std::string lib = std::string(FURLAB_TEST_SOURCE_DIR) + "/presets/library/";
    test::CliRun r = test::run_cli({"preset", "check", lib + "seed-hairball.json", lib + "windswept.json"});
    EXPECT_EQ(r.rc, 0) << r.out;
    fs::path warn = tmp("warn.json");
    std::ofstream(warn) << R"({"format": "furlab-preset", "version": 1, "params": {"shell": 3}})";
    r = test::run_cli({"preset", "check", warn.string()});
    EXPECT_EQ(r.rc, 0);
    EXPECT_NE(r.out.find(warn.string() + ": /params/shell: unknown parameter (did you mean \"shells\"?); ignored"),
              std::string::npos) << r.out;
    EXPECT_EQ(test::run_cli({"preset", "check", "--strict", warn.string()}).rc, 1);
    EXPECT_EQ(test::run_cli({"preset", "check", "/no/such.json"}).rc, 1);
    EXPECT_EQ(test::run_cli({"preset", "check"}).rc, 2);
    fs::remove(warn);
}

// Ctrl+C during a clip of big frames: the furlab executable, signalled once it has
// written its first frame's progress line, stops within a batch of shells rather than
// after the frame (an 8192x8192 WebP used to exit 83 s after the signal), exits 130
// and writes no .webp. The time from the signal to the exit is printed, not asserted.
TEST(CliRender, CtrlCStopsABigClipWithinAFrame) {
    const fs::path dir = fs::temp_directory_path() / ("furlab-ctrlc-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string err = (dir / "err.txt").string(), out = (dir / "big.webp").string();
    const std::string script = std::string("\"") + FURLAB_TEST_BINARY +
        "\" render --frames 3 --size 1536x1536 --set shells=60 --out '" + out + "' 2> '" + err + R"(' > /dev/null &
P=$!
for i in $(seq 1 1200); do grep -q 'frame 1/3' ')" + err + R"(' && break; kill -0 $P 2> /dev/null || exit 3; sleep 0.1; done
T0=$(date +%s.%N); kill -INT $P; wait $P; RC=$?; T1=$(date +%s.%N)
echo "stopped $(awk -v a="$T0" -v b="$T1" 'BEGIN { printf "%.2f", b - a }') s after SIGINT" >&2
exit $RC)";
    std::ofstream(dir / "run.sh") << script;
    const int status = std::system(("bash '" + (dir / "run.sh").string() + "' 2> '" + (dir / "time.txt").string() + "'").c_str());
    std::cout << "[ measured ] " << slurp(dir / "time.txt");
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(err);
    EXPECT_NE(slurp(err).find("interrupted after 1 of 3 frames; no .webp written"), std::string::npos) << slurp(err);
    EXPECT_FALSE(fs::exists(out));
    fs::remove_all(dir);
}
