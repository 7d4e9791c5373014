// color_gltest.cpp: the linear lighting space end to end. The grade the post pass
// runs (shaders/grade.glsl) gives the CPU's params/color_space.cpp values for a
// known light; one stop more exposure doubles the light without a tone curve; a
// colour map is decoded from sRGB as the panel's colours are; the display space
// draws what furlab drew before linear light, byte for byte.
#include "assets/image_io.hpp"
#include "params/color_space.hpp"
#include "renderer/renderer.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"
#include "tests/gl/gl_test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 160, kH = 120;

Image draw(const Look& p) { return test::render_image(p, test::default_camera(p, kW, kH), kW, kH); }

// A copy of the shaders whose shells and base write the linear light `light`.
std::unique_ptr<Renderer> constant_light_renderer(const glm::vec3& light, fs::path& dir) {
    dir = test::once_dir("color-gl") / "shaders";
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& e : fs::directory_iterator(FURLAB_TEST_SHADER_DIR)) fs::copy(e.path(), dir / e.path().filename());
    std::ofstream(dir / "shell.frag", std::ios::trunc)
        << "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(" << light.x << ", " << light.y << ", " << light.z
        << ", 1.0); }\n";
    std::vector<ShaderDiagnostic> diags;
    return Renderer::create(dir, diags, test::assets());
}

glm::vec3 centre(const Image& img) {
    const uint8_t* px = img.at(img.width / 2, img.height / 2);
    return glm::vec3(px[0], px[1], px[2]);
}

}  // namespace

TEST(Color, TheGpusGradeIsTheCpus) {
    const glm::vec3 light(0.5f, 2.0f, 0.05f);
    fs::path dir;
    auto r = constant_light_renderer(light, dir);
    ASSERT_NE(r, nullptr);
    Look p;
    p.view.silhouette = Silhouette::none;
    for (Tonemap curve : {Tonemap::filmic, Tonemap::none})
        for (float ev : {-1.0f, 0.0f, 0.5f}) {
            p.view.tonemap = curve;
            p.view.exposure = ev;
            const Image img = test::render_image(p, r->default_camera(p, 1.0f * kW / kH), kW, kH, 0.0, r.get());
            const glm::vec3 want = 255.0f * graded(light, ev, curve), got = centre(img);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(got[c], want[c], 1.0) << "channel " << c << " at " << ev << " EV, curve " << int(curve);
        }
    // The display space writes the light as it is, clipped: no grade.
    p.view.lighting_space = LightingSpace::display;
    const glm::vec3 got = centre(test::render_image(p, r->default_camera(p, 1.0f * kW / kH), kW, kH, 0.0, r.get()));
    EXPECT_EQ(got, glm::vec3(128, 255, 13));
    fs::remove_all(dir);
}

// +1 EV with tonemap=none doubles the linear output, wherever it stays below 1.
TEST(Color, OneStopMoreDoublesTheLight) {
    Look p;
    p.view.tonemap = Tonemap::none;
    p.scene.background = glm::vec3(0.0f);  // light added over black: the contour doubles too
    p.view.exposure = -2.0f;
    const Image dim = draw(p);
    p.view.exposure = -1.0f;
    const Image bright = draw(p);
    double worst = 0, sum = 0;
    int n = 0;
    for (size_t i = 0; i < dim.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        const float a = srgb_to_linear(dim.rgba[i] / 255.0f);
        if (a < 0.01f || a > 0.45f) continue;  // too dark to tell its double from rounding, or near 1
        const double want = 255.0 * linear_to_srgb(2.0f * a);
        const double err = std::abs(bright.rgba[i] - want);
        worst = std::max(worst, err);
        sum += err;
        ++n;
    }
    ASSERT_GT(n, 1000) << "too few fur pixels to judge";
    std::printf("[ figures  ] +1 EV: %d channels, mean error %.3f of 255, worst %.2f\n", n, sum / n, worst);
    // Each 8-bit value of the dimmer frame is within half a step of its light; doubled,
    // that is at most 0.7 of a step of the brighter frame's code, plus its own half step.
    EXPECT_LE(worst, 1.25);
    EXPECT_LE(sum / n, 0.5);
}

// A grey colour map darkens the coat as the same grey tint does: both are sRGB,
// both decoded to light in the linear space (and neither in the display space).
TEST(Color, AColourMapIsDecodedAsThePanelsColoursAre) {
    const fs::path map = test::once_dir("color-gl") / "grey.png";
    Image img;
    img.width = img.height = 16;
    img.rgba.assign(16 * 16 * 4, 150);
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    std::string err;
    ASSERT_TRUE(write_png(map.string(), img, err)) << err;
    for (LightingSpace space : {LightingSpace::linear, LightingSpace::display}) {
        Look plain;
        plain.view.lighting_space = space;
        Look mapped = plain, tinted = plain;
        mapped.coats[0].color_map = map.string();
        const float grey = 150.0f / 255.0f;
        tinted.shader_params["u_tint"] = {{grey, grey, grey}, false};
        const Image m = draw(mapped), t = draw(tinted), none = draw(plain);
        EXPECT_GT(test::mean_abs_diff(m, none), 10.0) << "the map must darken the coat";
        EXPECT_LT(test::mean_abs_diff(m, t), 0.3) << "space " << int(space);
    }
}
