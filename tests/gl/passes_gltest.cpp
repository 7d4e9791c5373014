// passes_gltest.cpp: the frame's passes, timed with GL timer queries
// (renderer/pass_timer.hpp): the default look has a base, shells, fins and post pass,
// the march a march pass instead of shells, a bare look only base and shells; each
// time (wall and query) is finite and not negative, and together they fit in the
// frame's wall time.
// With timing off no pass is timed. `bench --json` gives their medians as "passes".
// Not a speed test: no time is compared with a goal.
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"

#include <epoxy/gl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>

using namespace furlab;

namespace {

std::vector<std::string> names(const std::vector<PassTime>& t) {
    std::vector<std::string> n;
    for (const PassTime& p : t) n.push_back(p.name);
    return n;
}

// The passes of one frame of `p`, drawn with timing on; `wall_ms` the frame's time.
std::vector<PassTime> timed_frame(const Look& p, double& wall_ms) {
    Renderer& r = test::renderer();
    r.set_pass_timing(true);
    RenderTarget target;
    std::string err;
    EXPECT_TRUE(target.create(160, 120, err)) << err;
    const auto t0 = std::chrono::steady_clock::now();
    r.draw(p, test::default_camera(p, 160, 120), 0.0, target);
    glFinish();
    wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::vector<PassTime> t = r.wait_for_pass_times();
    r.set_pass_timing(false);
    return t;
}

}  // namespace

TEST(Passes, EachPassOfTheFrameIsTimedInItsOrder) {
    Look p = test::seed_lit();
    double wall = 0;
    std::vector<PassTime> t = timed_frame(p, wall);
    EXPECT_EQ(names(t), (std::vector<std::string>{"base", "shells", "fins", "post"}));
    double sum = 0;
    for (const PassTime& x : t) {
        EXPECT_TRUE(std::isfinite(x.ms) && x.ms >= 0) << x.name << " " << x.ms;
        EXPECT_TRUE(std::isfinite(x.gpu_ms) && x.gpu_ms >= 0) << x.name << " " << x.gpu_ms;
        sum += x.ms;
    }
    std::cout << "[ measured ] default look at 160x120: passes " << sum << " ms of a " << wall << " ms frame\n";
    EXPECT_LE(sum, wall * 1.05 + 1.0) << "the passes took longer than the frame";

    Look march = p;
    march.view.method = Method::march;
    EXPECT_EQ(names(timed_frame(march, wall)), (std::vector<std::string>{"base", "march", "fins", "post"}));
    Look bare = p;
    bare.view.silhouette = Silhouette::none;
    bare.view.blur = Blur::none;
    bare.view.antialias = false;
    // Linear light is graded in the post pass even with nothing to filter.
    EXPECT_EQ(names(timed_frame(bare, wall)), (std::vector<std::string>{"base", "shells", "post"}));
    bare.view.lighting_space = LightingSpace::display;
    EXPECT_EQ(names(timed_frame(bare, wall)), (std::vector<std::string>{"base", "shells"}));
}

TEST(Passes, OffTimesNothing) {
    Renderer& r = test::renderer();
    r.set_pass_timing(true);
    Look p = test::seed_lit();
    double wall = 0;
    ASSERT_FALSE(timed_frame(p, wall).empty());
    // A frame drawn with timing off leaves the last timed frame's times as they were.
    const std::vector<PassTime> before = r.wait_for_pass_times();
    Look other = p;
    other.view.shells = 4;
    test::render_image(other, test::default_camera(other, 64, 48), 64, 48);
    glFinish();
    EXPECT_EQ(names(r.pass_times()), names(before));
    EXPECT_EQ(r.pass_times().size(), before.size());
}

TEST(Passes, BenchJsonGivesThePassMedians) {
    test::CliRun r = test::run_cli({"bench", "--size", "64x48", "--frames", "3", "--json"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("passes") && j.contains("passes_gpu")) << r.out;
    for (const char* k : {"base", "shells", "fins", "post"}) {
        ASSERT_TRUE(j["passes"].contains(k) && j["passes_gpu"].contains(k)) << k << ": " << r.out;
        EXPECT_GE(j["passes"][k].get<double>(), 0.0);
    }
    r = test::run_cli({"bench", "--size", "64x48", "--frames", "3", "--json", "--no-passes"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["passes"].empty()) << r.out;
}
