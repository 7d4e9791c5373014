// lighting_gltest.cpp: the `lighting` switch (shaders/lighting.glsl, kajiya_kay.glsl).
// blinn_phong is the default and ignores every Kajiya-Kay setting (bit for bit: its
// variant compiles none of that code; the library thumbnails hold it to the looks
// from before); kajiya_kay looks different and each of its settings changes the picture.
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace furlab;

namespace {

Image render(const Look& p, int w, int h) { return test::render_image(p, test::default_camera(p, w, h), w, h); }

using test::mean_abs_diff;

Look calm(Lighting lighting) {
    Look p = test::seed_lit();
    p.motion.wind_strength = 0;
    p.motion.gravity = 0;
    p.coats[0].lighting = lighting;
    return p;
}

// Every Kajiya-Kay setting moved well away from its default.
Look with_other_kajiya_kay_settings(Look p) {
    p.coats[0].primary_shift = -0.4f;
    p.coats[0].secondary_shift = 0.4f;
    p.coats[0].primary_gloss = 8.0f;
    p.coats[0].secondary_gloss = 128.0f;
    p.coats[0].primary_strength = 1.2f;
    p.coats[0].secondary_strength = 1.2f;
    return p;
}

// The highlight of `lit` over `matte` (the same render without it): the brighter
// difference of the three channels per pixel, 0 where the highlight adds nothing.
std::vector<double> highlight(const Image& lit, const Image& matte) {
    std::vector<double> out(static_cast<size_t>(lit.width) * lit.height, 0.0);
    for (size_t i = 0; i < out.size(); ++i)
        for (size_t c = 0; c < 3; ++c)
            out[i] = std::max(out[i], static_cast<double>(lit.rgba[i * 4 + c]) - matte.rgba[i * 4 + c]);
    return out;
}

struct Spot {
    double x = 0, y = 0, weight = 0;
};

// Intensity-weighted centroid of a highlight.
Spot centroid(const std::vector<double>& light, int w) {
    Spot s;
    for (size_t i = 0; i < light.size(); ++i) {
        s.x += light[i] * static_cast<double>(i % static_cast<size_t>(w));
        s.y += light[i] * static_cast<double>(i / static_cast<size_t>(w));
        s.weight += light[i];
    }
    if (s.weight > 0) s.x /= s.weight, s.y /= s.weight;
    return s;
}

// Intensity-weighted mean distance of a highlight from point `from`, in pixels.
double mean_distance(const std::vector<double>& light, int w, Spot from) {
    double sum = 0, weight = 0;
    for (size_t i = 0; i < light.size(); ++i) {
        double dx = static_cast<double>(i % static_cast<size_t>(w)) - from.x;
        double dy = static_cast<double>(i / static_cast<size_t>(w)) - from.y;
        sum += light[i] * std::sqrt(dx * dx + dy * dy);
        weight += light[i];
    }
    return weight > 0 ? sum / weight : 0.0;
}

}  // namespace

TEST(Lighting, BlinnPhongIsTheDefaultAndIgnoresTheKajiyaKaySettings) {
    EXPECT_EQ(Coat{}.lighting, Lighting::blinn_phong);
    EXPECT_NE(variant_defines(Look{}).find("#define FURLAB_LIGHTING 0\n"), std::string::npos);
    for (Pattern pattern : {Pattern::seed, Pattern::strands}) {
        Look p = calm(Lighting::blinn_phong);
        p.coats[0].pattern = pattern;
        EXPECT_EQ(render(p, 160, 120).rgba, render(with_other_kajiya_kay_settings(p), 160, 120).rgba)
            << "pattern " << static_cast<int>(pattern);
    }
}

TEST(Lighting, KajiyaKayLooksDifferent) {
    for (Pattern pattern : {Pattern::seed, Pattern::strands}) {
        Look bp = calm(Lighting::blinn_phong), kk = calm(Lighting::kajiya_kay);
        bp.coats[0].pattern = kk.coats[0].pattern = pattern;
        // Measured 3.9 (seed) and 3.4 (strands) levels of 255.
        EXPECT_GT(mean_abs_diff(render(bp, 160, 120), render(kk, 160, 120)), 1.0) << static_cast<int>(pattern);
    }
}

TEST(Lighting, EveryKajiyaKaySettingChangesThePicture) {
    const Look base = calm(Lighting::kajiya_kay);
    const Look other = with_other_kajiya_kay_settings(base);
    const Image ref = render(base, 160, 120);
    struct Knob {
        const char* name;
        float Coat::* member;
    };
    for (Knob k : {Knob{"primary_shift", &Coat::primary_shift}, Knob{"secondary_shift", &Coat::secondary_shift},
                   Knob{"primary_gloss", &Coat::primary_gloss}, Knob{"secondary_gloss", &Coat::secondary_gloss},
                   Knob{"primary_strength", &Coat::primary_strength},
                   Knob{"secondary_strength", &Coat::secondary_strength}}) {
        Look p = base;
        p.coats[0].*k.member = other.coats[0].*k.member;
        EXPECT_GT(mean_abs_diff(ref, render(p, 160, 120)), 0.05) << k.name;
    }
}

// primary_shift's description (params/fur_params.cpp): on standing fur, positive moves
// the white highlight away from where Blinn-Phong's would be, negative towards it.
// Each highlight is a render minus the same render with its strengths at 0 (the
// highlight alone on the default sphere is faint: its band sits where the fur turns
// from the light, so highlight-only renders with ambient and diffuse at 0 came out
// nearly black; the difference keeps every level it adds). Blinn-Phong's highlight
// (its specular on minus off) gives the point the distances are measured from.
TEST(Lighting, PrimaryShiftMovesTheHighlightAlongTheStrand) {
    constexpr int kW = 320, kH = 240;
    Look bp = calm(Lighting::blinn_phong);
    Look bp_matte = bp;
    bp_matte.coats[0].specular = 0.0f;
    const Spot blinn_phong = centroid(highlight(render(bp, kW, kH), render(bp_matte, kW, kH)), kW);
    ASSERT_GT(blinn_phong.weight, 0.0);

    // The primary alone, strong and broad, so that its band is plain at either shift.
    Look kk = calm(Lighting::kajiya_kay);
    kk.coats[0].secondary_strength = 0.0f;
    kk.coats[0].primary_strength = 2.0f;
    kk.coats[0].primary_gloss = 8.0f;
    Look matte = kk;
    matte.coats[0].primary_strength = 0.0f;
    const Image matte_image = render(matte, kW, kH);
    double distance[2];
    const float shifts[2] = {-0.3f, 0.3f};
    for (int i = 0; i < 2; ++i) {
        Look p = kk;
        p.coats[0].primary_shift = shifts[i];
        std::vector<double> light = highlight(render(p, kW, kH), matte_image);
        ASSERT_GT(centroid(light, kW).weight, 0.0) << "no highlight at shift " << shifts[i];
        distance[i] = mean_distance(light, kW, blinn_phong);
    }
    std::printf("[ figures  ] Blinn-Phong highlight at (%.1f, %.1f); Kajiya-Kay primary's mean distance from it: "
                "%.1f px at shift -0.3, %.1f px at +0.3\n",
                blinn_phong.x, blinn_phong.y, distance[0], distance[1]);
    EXPECT_GT(distance[1], distance[0] + 5.0);

    // With the strengths at 0 the shift changes nothing: what moved above is the highlight.
    Look a = matte, b = matte;
    a.coats[0].primary_shift = -0.3f;
    b.coats[0].primary_shift = 0.3f;
    EXPECT_EQ(render(a, kW, kH).rgba, render(b, kW, kH).rgba);
}
