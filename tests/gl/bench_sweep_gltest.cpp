// bench_sweep_gltest.cpp: `furlab bench --sweep` end to end, in-process: a row per
// value in the order given (parameters and sizes), the JSON form, and each bad spec
// refused with its message before any frame is drawn; the caller's GL context is
// left as it was. Speed itself is never asserted.
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_environment.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace furlab;

TEST(CliBenchSweep, OneRowPerShellCountInOrder) {
    test::CliRun r = test::run_cli({"bench", "--size", "64x48", "--frames", "3", "--sweep", "shells=4,8,16"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const size_t a = r.out.find("\n| 4 |"), b = r.out.find("\n| 8 |"), c = r.out.find("\n| 16 |");
    ASSERT_NE(a, std::string::npos) << r.out;
    ASSERT_NE(b, std::string::npos) << r.out;
    ASSERT_NE(c, std::string::npos) << r.out;
    EXPECT_LT(a, b);
    EXPECT_LT(b, c);
    EXPECT_NE(r.out.find("| 1.00x |"), std::string::npos) << r.out;  // the first row against itself
}

TEST(CliBenchSweep, SizesInJson) {
    test::CliRun r = test::run_cli({"bench", "--frames", "3", "--json", "--sweep=size=32x24,64x48"});
    ASSERT_EQ(r.rc, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["sweep"], "size");
    EXPECT_EQ(j["frames_each"], 3);
    ASSERT_EQ(j["rows"].size(), 2u);
    EXPECT_EQ(j["rows"][0]["width"], 32);
    EXPECT_EQ(j["rows"][1]["height"], 48);
    for (const auto& row : j["rows"]) {
        EXPECT_GT(row["fps_median"].get<double>(), 0.0);
        EXPECT_GE(row["frame_ms_p95"].get<double>(), row["frame_ms_median"].get<double>());
    }
}

TEST(CliBenchSweep, BadSpecsAreRefusedWithTheirMessage) {
    struct Case {
        std::vector<std::string> args;
        int rc;
        std::string says;
    };
    for (const Case& c : std::vector<Case>{
             {{"--sweep", "nope=1,2"}, 1, "unknown parameter 'nope'"},
             {{"--sweep", "coats.3.length=0.1,0.2"}, 1, "there is no coat 3"},
             {{"--sweep", "shells=8,999"}, 1, "shells: expected an integer in 1..256, got '999'"},
             {{"--sweep", "shells=8"}, 1, "at least two values"},
             {{"--sweep", "root_color=1,2"}, 1, "cannot be swept"},
             {{"--sweep", "size=3x,4x4"}, 1, "expected WIDTHxHEIGHT"},
             {{"--sweep", "shells"}, 1, "expected KEY=V1,V2"},
             {{"--sweep"}, 2, "--sweep needs"},
             {{"--reload", "--sweep", "shells=1,2"}, 2, "give one"},
         }) {
        std::vector<std::string> args = {"bench"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        test::CliRun r = test::run_cli(args);
        EXPECT_EQ(r.rc, c.rc) << c.args.back() << "\n" << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

// The sweep's own context and targets go before the command returns, and nothing of
// the caller's context with them: the GL tests' shared renderer draws the same frame
// before and after a sweep ran in the same process.
TEST(CliBenchSweep, LeavesTheCallersContextAsItWas) {
    Renderer& renderer = test::renderer();
    Look p;
    auto draw = [&] {
        RenderTarget t;
        std::string err;
        EXPECT_TRUE(t.create(96, 72, err)) << err;
        renderer.draw(p, renderer.default_camera(p, 96.0f / 72), 0.0, t);
        return t.read_pixels();
    };
    const Image before = draw();
    ASSERT_EQ(test::run_cli({"bench", "--size", "64x48", "--frames", "3", "--sweep", "shells=4,8"}).rc, 0);
    EXPECT_TRUE(draw().rgba == before.rgba) << "the frame changed after the sweep";
}
