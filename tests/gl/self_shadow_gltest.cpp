// self_shadow_gltest.cpp: the fur's shadow on itself (self_shadow, the deep opacity
// map) and the shadow-catching ground. With the key light from the side, the half of
// the coat's lit side where the light grazes it loses at least 30% of the key's light
// and the half facing the light at most 10%, in both methods and both patterns;
// self_shadow 0 is the look without it, byte for byte. With the ground, the ground
// under the model is darker than the ground away from it.
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"

#include "params/coats.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

using namespace furlab;

namespace {

constexpr int kW = 240, kH = 180;

Image render(const Look& p) { return test::render_image(p, test::default_camera(p, kW, kH), kW, kH); }

double luminance(const uint8_t* px) { return 0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2]; }

Look from_the_side(Method m, Pattern pattern) {
    Look p = test::seed_lit();
    p.view.method = m;
    p.coats[0].pattern = pattern;
    if (pattern == Pattern::strands) p.coats[0].lighting = Lighting::kajiya_kay;
    p.coats[0].inner_shadow = 0.0f;  // the seed's constant, which self-shadowing stands in for
    p.coats[0].ambient = 0.0f;       // the key light alone: what self-shadowing dims
    p.motion.wind_strength = p.motion.gravity = 0.0f;
    p.scene.background = glm::vec3(0.0f);
    p.scene.light_dir = {1.0f, 0.0f, 0.0f};  // from the right, square to the view
    p.scene.light_follows_camera = true;     // (x right, y up, z towards the viewer)
    return p;
}

struct Halves {
    double far = 0, lit = 0;  // mean luminance of the fur on the two halves of its lit side
};

// The key lights the sphere's right half (x right of its middle). Of that, the half
// nearest the light is where the surface faces it within 60 degrees (n.l > 0.5, the
// outer half of the disc's right side, as the view is nearly orthographic) and the far
// half where the light grazes it (0 < n.l < 0.5): equal areas of the sphere. The
// fur's pixels are those the frame without self-shadowing shows lighter than the
// black background; the same pixels are measured in both frames.
std::pair<Halves, Halves> halves(Look p) {
    p.scene.self_shadow = 0.0f;
    const Image off = render(p);
    p.scene.self_shadow = 1.0f;
    const Image on = render(p);
    // The disc's middle and radius from the fur's extent along the middle row.
    int left = kW, right = -1;
    for (int x = 0; x < kW; ++x)
        if (luminance(off.at(x, kH / 2)) >= 2.0) {
            left = std::min(left, x);
            right = std::max(right, x);
        }
    const double middle = 0.5 * (left + right), radius = 0.5 * (right - left);
    Halves a, b;
    double n_far = 0, n_lit = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const double l_off = luminance(off.at(x, y));
            const double n_dot_l = (x - middle) / radius;
            if (l_off < 2.0 || n_dot_l <= 0.0) continue;
            const bool far = n_dot_l < 0.5;
            (far ? a.far : a.lit) += l_off;
            (far ? b.far : b.lit) += luminance(on.at(x, y));
            (far ? n_far : n_lit) += 1;
        }
    a.far /= n_far;
    b.far /= n_far;
    a.lit /= n_lit;
    b.lit /= n_lit;
    return {a, b};
}

}  // namespace

TEST(SelfShadow, AKeyFromTheSideDarkensTheFarHalfAndSparesTheLitHalf) {
    for (Method m : {Method::shells, Method::march})
        for (Pattern pattern : {Pattern::seed, Pattern::strands}) {
            const auto [off, on] = halves(from_the_side(m, pattern));
            const double far = on.far / off.far, lit = on.lit / off.lit;
            std::printf("[ figures  ] method %d, pattern %d: far half %.1f -> %.1f (%.3f), lit half %.1f -> %.1f "
                        "(%.3f)\n", int(m), int(pattern), off.far, on.far, far, off.lit, on.lit, lit);
            EXPECT_LE(far, 0.70) << "method " << int(m) << ", pattern " << int(pattern);
            EXPECT_GE(lit, 0.90) << "method " << int(m) << ", pattern " << int(pattern);
        }
}

TEST(SelfShadow, TwoCoatsShadowEachOther) {
    // An undercoat under strand guard hairs: both coats' layers in the one map.
    for (Method m : {Method::shells, Method::march}) {
        Look p = from_the_side(m, Pattern::seed);
        p.coats[0].length = 0.07f;
        Coat guard = p.coats[0];
        guard.length = 0.12f;
        guard.pattern = Pattern::strands;
        guard.lighting = Lighting::kajiya_kay;
        ASSERT_TRUE(insert_coat(p, 1, guard));
        const auto [off, on] = halves(p);
        const double far = on.far / off.far, lit = on.lit / off.lit;
        std::printf("[ figures  ] two coats, method %d: far half %.3f, lit half %.3f\n", int(m), far, lit);
        EXPECT_LE(far, 0.70) << "method " << int(m);
        EXPECT_GE(lit, 0.90) << "method " << int(m);
    }
}

TEST(SelfShadow, ZeroIsTheLookWithout) {
    Look p = from_the_side(Method::shells, Pattern::seed);
    const Image without = render(p);
    p.scene.self_shadow = 1.0f;
    (void)render(p);  // the opacity map made and drawn once
    p.scene.self_shadow = 0.0f;
    const Image again = render(p);
    EXPECT_TRUE(without.rgba == again.rgba);
}

TEST(Ground, TheGroundUnderTheModelIsDarkerThanAwayFromIt) {
    for (bool self_shadow : {false, true}) {
        Look p = test::seed_lit();
        p.motion.wind_strength = p.motion.gravity = 0.0f;
        p.scene.background = glm::vec3(0.5f);
        p.scene.light_dir = {0.2f, 1.0f, 0.2f};  // from above: the shadow falls under the sphere
        p.scene.ground = true;
        p.scene.self_shadow = self_shadow ? 1.0f : 0.0f;
        const Image img = render(p);
        p.scene.ground = false;
        const Image bare = render(p);
        // The rows just under the fur's lowest pixel, in the middle third and at the sides.
        int bottom = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x)
                if (std::abs(luminance(bare.at(x, y)) - luminance(bare.at(0, 0))) > 4.0) bottom = std::max(bottom, y);
        double under = 0, away = 0, n_under = 0, n_away = 0;
        for (int y = bottom + 2; y < std::min(bottom + 12, kH); ++y)
            for (int x = 0; x < kW; ++x) {
                if (x > kW / 3 && x < 2 * kW / 3) {
                    under += luminance(img.at(x, y));
                    n_under += 1;
                } else if (x < kW / 10 || x > kW - kW / 10) {
                    away += luminance(img.at(x, y));
                    n_away += 1;
                }
            }
        ASSERT_GT(n_under, 0);
        under /= n_under;
        away /= n_away;
        std::printf("[ figures  ] self_shadow %d: ground under the sphere %.1f, away %.1f (background %.1f)\n",
                    int(self_shadow), under, away, luminance(bare.at(0, 0)));
        EXPECT_LT(under, away - 15.0);
        EXPECT_GT(away, luminance(bare.at(0, 0)) - 3.0) << "away from the model the ground is the background";
    }
}
