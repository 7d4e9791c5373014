// rig_gltest.cpp: the light rig (key, fill, rim; shaders/lighting.glsl). A light at
// intensity 0 changes nothing, byte for byte, whatever its colour; the rig's program
// with a white key alone draws what the one light draws; a fill from the key's
// opposite side lights the key's shadow side, in both methods and on the fins; a
// coloured key tints the lit side; a rim light from behind brightens the contour.
#include "params/color_space.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace furlab;

namespace {

constexpr int kW = 200, kH = 150;

Image render(const Look& p) { return test::render_image(p, test::default_camera(p, kW, kH), kW, kH); }

bool same(const Image& a, const Image& b) { return a.rgba == b.rgba; }

// A calm look lit from the right (+x, a little up and in front), so that the left
// half of the sphere is the key's shadow side.
Look side_lit(Method method) {
    Look p;
    p.view.method = method;
    p.motion.wind_strength = p.motion.gravity = 0.0f;
    p.scene.light_dir = {1.0f, 0.2f, 0.3f};
    p.scene.fill_dir = {-1.0f, 0.2f, 0.3f};
    p.scene.background = glm::vec3(0.0f);
    return p;
}

// Mean of one channel (3: the luminance) over the pixels of columns [x0, x1) that
// are not background (black).
double mean_in(const Image& img, int x0, int x1, int channel = 3) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const uint8_t* px = img.at(x, y);
            if (px[0] + px[1] + px[2] == 0) continue;
            sum += channel == 3 ? 0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2] : px[channel];
            ++n;
        }
    return n ? sum / n : 0.0;
}

}  // namespace

TEST(Rig, ALightThatIsOffChangesNothing) {
    const Look p = side_lit(Method::shells);
    Look off = p;
    off.scene.fill_color = {1.0f, 0.0f, 0.0f};
    off.scene.rim_color = {0.0f, 0.0f, 1.0f};
    off.scene.fill_dir = {0.0f, -1.0f, 0.0f};
    EXPECT_TRUE(same(render(p), render(off)));
}

// The rig's program (compiled in by a key that is not exactly 1) with only the key
// on draws what the one light's program draws, within rounding.
TEST(Rig, AKeyAloneInTheRigsProgramIsTheOneLight) {
    for (Method m : {Method::shells, Method::march}) {
        const Look p = side_lit(m);
        Look rig = p;
        rig.scene.key_intensity = 1.0f - 1.0f / 4096.0f;
        const Image a = render(p), b = render(rig);
        EXPECT_FALSE(same(a, b)) << "a key of another strength must compile the rig";
        EXPECT_LT(test::mean_abs_diff(a, b), 0.25) << "method " << int(m);
    }
}

TEST(Rig, TheFillLightsTheKeysShadowSide) {
    for (Method m : {Method::shells, Method::march}) {
        const Look key = side_lit(m);
        Look fill = key;
        fill.scene.fill_intensity = 0.8f;
        const Image a = render(key), b = render(fill);
        const double shadow_before = mean_in(a, 0, kW / 3), shadow_after = mean_in(b, 0, kW / 3);
        const double lit_before = mean_in(a, 2 * kW / 3, kW), lit_after = mean_in(b, 2 * kW / 3, kW);
        std::printf("[ figures  ] method %d: shadow side %.1f -> %.1f, lit side %.1f -> %.1f\n", int(m), shadow_before,
                    shadow_after, lit_before, lit_after);
        EXPECT_GT(shadow_after, shadow_before * 1.3) << "method " << int(m);
        EXPECT_LT(lit_after, lit_before * 1.1) << "method " << int(m);
    }
}

TEST(Rig, AColouredKeyTintsTheLitSideAndTheFillTheShadowSide) {
    Look p = side_lit(Method::shells);
    p.scene.key_color = {1.0f, 0.5f, 0.3f};
    p.scene.fill_color = {0.3f, 0.5f, 1.0f};
    p.scene.fill_intensity = 1.0f;
    const Image white = render(side_lit(Method::shells)), tinted = render(p);
    auto warmth = [](const Image& img, int x0, int x1) { return mean_in(img, x0, x1, 0) / mean_in(img, x0, x1, 2); };
    EXPECT_GT(warmth(tinted, 2 * kW / 3, kW), 1.4 * warmth(white, 2 * kW / 3, kW));  // redder where the key lights
    EXPECT_LT(warmth(tinted, 0, kW / 3), warmth(tinted, 2 * kW / 3, kW) / 1.4);      // bluer where the fill does
}

TEST(Rig, ARimFromBehindBrightensTheContour) {
    Look p = side_lit(Method::shells);
    p.scene.light_dir = {0.0f, 0.3f, 1.0f};  // from the camera's side
    Look rim = p;
    // The default: behind the model, above and to the left, seen from the camera (one
    // straight behind would meet the contour's normals at 90 degrees: no diffuse).
    rim.scene.rim_intensity = 2.0f;
    rim.scene.light_follows_camera = true;    // (so "behind" is behind for this camera)
    p.scene.light_follows_camera = true;
    const Image a = render(p), b = render(rim);
    // The contour on the rim's side (the upper left quarter): pixels of fur with
    // background within 6 pixels of them; the inside: the rest of that quarter.
    double before = 0, after = 0, inside_before = 0, inside_after = 0;
    int n = 0, m = 0;
    for (int y = 6; y < kH / 2; ++y)
        for (int x = 6; x < kW / 2; ++x) {
            const uint8_t* pa = a.at(x, y);
            if (pa[0] + pa[1] + pa[2] == 0) continue;
            bool near_edge = false;
            for (int d = -6; d <= 6 && !near_edge; d += 3)
                near_edge = a.at(x + d, y)[1] == 0 && a.at(x + d, y)[0] == 0 || a.at(x, y + d)[1] == 0 && a.at(x, y + d)[0] == 0;
            (near_edge ? before : inside_before) += pa[1];
            (near_edge ? after : inside_after) += b.at(x, y)[1];
            (near_edge ? n : m) += 1;
        }
    ASSERT_GT(n, 100);
    std::printf("[ figures  ] rim: contour %.1f -> %.1f, inside %.1f -> %.1f\n", before / n, after / n,
                inside_before / m, inside_after / m);
    EXPECT_GT(after / n, before / n + 5.0);  // measured +6.8 (+1.6 inside)
    EXPECT_GT((after - before) / n, 2.0 * (inside_after - inside_before) / m);
}
