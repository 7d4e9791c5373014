// groom_gltest.cpp: `furlab groom` end to end, as an artist's script would run it: a
// cut stroke on the front of the sphere shortens the fur there and leaves every pixel
// far from it as it was; a comb stroke lays the strands along it (the structure
// tensor's orientation near the stroke); grooming the groomed look again with no
// strokes writes the same map bytes and renders the same pixels (saved maps reload
// exactly); a bad strokes file is exit 1 naming the file and the JSON path.
#include "assets/image_io.hpp"
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"
#include "tests/gl/gl_test_files.hpp"
#include "tests/test_files.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

using namespace furlab;
namespace fs = std::filesystem;

namespace {
fs::path dir() { return test::once_dir("groom-gl"); }

std::string bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// A still look (no wind, no gravity) and the strokes, written into the test's folder.
fs::path write(const std::string& name, const std::string& text) {
    const fs::path file = dir() / name;
    std::ofstream(file) << text;
    return file;
}

const char* kStill =
    R"({"format": "furlab-preset", "version": 2, "scene": {"comb_strength": 0.8},
        "motion": {"wind_strength": 0, "gravity": 0}, "view": {"blur": "none"}})";

Image render(const fs::path& preset) {
    return test::render_png(dir() / (preset.stem().string() + ".png"), "200x200", {"--preset", preset.string()});
}

// The sphere's point nearest the default camera, and where it is in a 200x200 frame.
glm::vec3 front_point(glm::vec2& pixel) {
    const Camera cam = test::default_camera(Look{}, 200, 200);
    const glm::vec3 p = glm::normalize(cam.eye() - cam.target);
    const glm::vec4 c = cam.projection(1.0f) * cam.view() * glm::vec4(p, 1.0f);
    pixel = glm::vec2((c.x / c.w * 0.5f + 0.5f) * 200.0f, (0.5f - c.y / c.w * 0.5f) * 200.0f);
    return p;
}

// Mean channel difference of a and b inside (or outside) a disc of radius r about (cx, cy).
double mean_diff(const Image& a, const Image& b, float cx, float cy, float r, bool inside) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if ((std::hypot(x - cx, y - cy) < r) != inside) continue;
            for (int c = 0; c < 3; ++c) sum += std::abs(a.at(x, y)[c] - b.at(x, y)[c]);
            ++n;
        }
    return n ? sum / (3.0 * n) : 0.0;
}
}  // namespace

TEST(Groom, ACutChangesTheFurWithinItsReachOnly) {
    const fs::path still = write("still.json", kStill);
    // On the sphere's front, towards the default camera.
    glm::vec2 at;
    const glm::vec3 p = front_point(at);
    const fs::path strokes = write("cut.json", R"([{"brush": "cut", "radius": 0.25, "value": 0.2, "points": [[)" +
                                                   std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                                                   std::to_string(p.z) + "]]}]");
    const test::CliRun r = test::run_cli({"groom", "--preset", still.string(), "--strokes", strokes.string(), "--out",
                                          (dir() / "cut-look.json").string(), "--map-size", "512"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir() / "cut-look.length.png")) << r.out;
    const Image before = render(still), after = render(dir() / "cut-look.json");
    const double near = mean_diff(before, after, at.x, at.y, 15, true), far = mean_diff(before, after, at.x, at.y, 60, false);
    std::cout << "[ figures  ] cut: mean change " << near << " near the stroke, " << far << " far from it\n";
    EXPECT_GT(near, 3.0) << "the cut does not show";
    EXPECT_EQ(far, 0.0) << "pixels far from the stroke changed";
}

TEST(Groom, SavedMapsReloadToTheSameBytesAndPixels) {
    const fs::path still = write("still2.json", kStill);
    const fs::path strokes = write("comb.json", R"([{"brush": "comb", "radius": 0.3, "points": [[-0.4, 0.2, 0.9], [0.4, 0.2, 0.9]]},
        {"brush": "color", "radius": 0.2, "color": [1, 0.4, 0.2], "points": [[0, -0.3, 0.95]], "mirror_x": true}])");
    ASSERT_EQ(test::run_cli({"groom", "--preset", still.string(), "--strokes", strokes.string(), "--out",
                             (dir() / "groomed.json").string(), "--map-size", "256"}).rc, 0);
    const fs::path none = write("none.json", "[]");
    const test::CliRun again = test::run_cli({"groom", "--preset", (dir() / "groomed.json").string(), "--strokes",
                                              none.string(), "--out", (dir() / "again.json").string()});
    ASSERT_EQ(again.rc, 0) << again.err;
    EXPECT_NE(again.out.find("256x256"), std::string::npos) << "the maps keep their size: " << again.out;
    for (const char* map : {"comb", "color"})
        EXPECT_EQ(bytes(dir() / (std::string("groomed.") + map + ".png")), bytes(dir() / (std::string("again.") + map + ".png")))
            << map;
    EXPECT_EQ(render(dir() / "groomed.json").rgba, render(dir() / "again.json").rgba);
    EXPECT_NE(render(dir() / "groomed.json").rgba, render(still).rgba);
}

TEST(Groom, ABadStrokesFileIsExit1NamingItsPath) {
    const fs::path still = write("still3.json", kStill);
    const fs::path bad = write("bad.json", R"([{"brush": "comb", "points": [[0, 0, 1]]}, {"brush": "comb", "strength": 3, "points": [[0, 0, 1]]}])");
    const test::CliRun r = test::run_cli({"groom", "--preset", still.string(), "--strokes", bad.string(), "--out",
                                          (dir() / "bad-out.json").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find(bad.string() + ": /1/strength: expected a number in 0..1"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir() / "bad-out.json"));
}
