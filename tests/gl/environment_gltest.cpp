// environment_gltest.cpp: the environment end to end, from .hdr files the test writes
// (write_hdr). A panorama red on its left half and blue on its right makes the fur
// facing left redder than the fur facing right, and turning it by 180 degrees swaps
// the two; the generated studio and sky light the coat, their highlights too; a file
// that is no .hdr is an error naming it, and the frame draws as without one.
#include "assets/environment.hpp"
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"
#include "tests/gl/gl_test_files.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 200, kH = 150;

Image render(const Look& p) { return test::render_image(p, test::default_camera(p, kW, kH), kW, kH); }

// Red where the panorama looks left (-x: u < 0.5), blue where it looks right.
fs::path red_left_blue_right() {
    FloatImage img;
    img.width = 64;
    img.height = 32;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const bool left = x < img.width / 2;
            img.rgb.insert(img.rgb.end(), {left ? 1.0f : 0.0f, 0.0f, left ? 0.0f : 1.0f});
        }
    const fs::path file = test::once_dir("environment-gl") / "red-left.hdr";
    std::string err;
    EXPECT_TRUE(write_hdr(file.string(), img, err)) << err;
    return file;
}

// Red over blue of the fur in columns [x0, x1).
double redness(const Image& img, int x0, int x1) {
    double r = 0, b = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = x0; x < x1; ++x) {
            r += img.at(x, y)[0];
            b += img.at(x, y)[2];
        }
    return r / std::max(b, 1.0);
}

Look lit_by(const fs::path& hdr) {
    Look p = test::seed_lit();
    p.motion.wind_strength = p.motion.gravity = 0.0f;
    p.scene.environment = Environment::file;
    p.scene.environment_path = hdr.string();
    p.scene.key_intensity = 0.0f;  // the environment alone
    p.coats[0].ambient = 1.0f;
    return p;
}

}  // namespace

TEST(Environment, FurFacingARedLeftIsRedderAndTurningItHalfwaySwapsTheSides) {
    Look p = lit_by(red_left_blue_right());
    ASSERT_EQ(test::assets().prepare(p), "");
    const Image img = render(p);
    const double left = redness(img, kW / 5, 2 * kW / 5), right = redness(img, 3 * kW / 5, 4 * kW / 5);
    p.scene.environment_rotation = 180.0f;
    const Image turned = render(p);
    const double left_turned = redness(turned, kW / 5, 2 * kW / 5), right_turned = redness(turned, 3 * kW / 5, 4 * kW / 5);
    std::printf("[ figures  ] red/blue: left %.2f, right %.2f; turned 180: left %.2f, right %.2f\n", left, right,
                left_turned, right_turned);
    EXPECT_GT(left, 2.0 * right);
    EXPECT_GT(right_turned, 2.0 * left_turned);
}

TEST(Environment, TheStudioAndTheSkyLightTheCoat) {
    Look none = test::seed_lit();
    none.motion.wind_strength = none.motion.gravity = 0.0f;
    const Image plain = render(none);
    for (Environment e : {Environment::studio, Environment::sky})
        for (Method m : {Method::shells, Method::march}) {
            Look p = none;
            p.scene.environment = e;
            p.view.method = m;
            Look dim = p;
            dim.scene.environment_intensity = 0.25f;
            const Image lit = render(p), dimmer = render(dim);
            EXPECT_GT(test::mean_abs_diff(lit, plain), 3.0) << int(e) << " " << int(m);
            EXPECT_GT(test::mean_abs_diff(lit, dimmer), 3.0) << "intensity must scale it";
        }
}

TEST(Environment, AFileThatIsNoHdrIsAnErrorAndTheFrameDrawsWithoutIt) {
    const fs::path junk = test::once_dir("environment-gl") / "junk.hdr";
    std::ofstream(junk, std::ios::binary) << "#?RADIANCE\nnot really\n";
    Look p = lit_by(junk);
    const std::string error = test::assets().prepare(p);
    EXPECT_NE(error.find(junk.string()), std::string::npos) << error;
    EXPECT_NE(error.find("not a Radiance .hdr image"), std::string::npos) << error;
    Look none = p;
    none.scene.environment = Environment::none;
    EXPECT_EQ(render(p).rgba, render(none).rgba);
    bool said = false;
    for (const std::string& n : test::renderer().notes()) said |= n.find("lighting without the environment") != std::string::npos;
    EXPECT_TRUE(said);
    // From the command line: exit 1, naming the file.
    const test::CliRun r = test::run_cli({"render", "--size", "64x48", "--set", "environment=" + junk.string(), "--out",
                              (test::once_dir("environment-gl") / "out.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("junk.hdr"), std::string::npos) << r.err;
}

// backdrop=environment: behind the model the camera sees the panorama (its left red,
// its right blue), brighter for more exposure, blurred softer; in display space, or
// without an environment, the background colour with a note.
TEST(Environment, TheBackdropIsThePanoramaTheCameraSees) {
    Look p = lit_by(red_left_blue_right());
    p.scene.backdrop = Backdrop::environment;
    const Image img = render(p);
    const double left = redness(img, 0, kW / 10), right = redness(img, kW - kW / 10, kW);
    std::printf("[ figures  ] backdrop red/blue: left edge %.2f, right edge %.2f\n", left, right);
    EXPECT_GT(left, 4.0);
    EXPECT_LT(right, 0.25);
    p.view.exposure = -2.0f;
    const Image darker = render(p);
    EXPECT_LT(darker.at(2, kH / 2)[0] + 20, img.at(2, kH / 2)[0]) << "the backdrop is exposed as the fur is";
    p.view.exposure = 0.0f;
    p.scene.backdrop = Backdrop::environment_blurred;
    const Image blurred = render(p);
    // At the panorama's seam between red and blue (straight ahead or behind), the blur
    // mixes the two over more pixels: fewer pure red or pure blue pixels in the top row.
    auto pure = [](const Image& im) {
        int n = 0;
        for (int x = 0; x < kW; ++x) n += im.at(x, 2)[0] < 8 || im.at(x, 2)[2] < 8;
        return n;
    };
    EXPECT_LT(pure(blurred), pure(img));
    for (bool display : {true, false}) {
        Look q = p;
        q.scene.backdrop = Backdrop::environment;
        q.scene.background = glm::vec3(0.0f, 1.0f, 0.0f);
        if (display) q.view.lighting_space = LightingSpace::display;
        else q.scene.environment = Environment::none;
        const Image plain = render(q);
        EXPECT_EQ(plain.at(1, 1)[1], 255) << "the background colour, " << (display ? "display" : "no environment");
        EXPECT_EQ(plain.at(1, 1)[0], 0);
    }
}
