// lighting_gltest.cpp: the `lighting` switch (shaders/lighting.glsl, kajiya_kay.glsl).
// blinn_phong is the default and ignores every Kajiya-Kay setting (bit for bit: its
// variant compiles none of that code; the library thumbnails hold it to the looks
// from before); kajiya_kay looks different and each of its settings changes the picture.
#include "tests/gl/gl_environment.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace furlab;

namespace {

Image render(const FurParams& p, int w, int h) {
    RenderTarget target;
    std::string err;
    EXPECT_TRUE(target.create(w, h, err)) << err;
    Renderer& r = test::renderer();
    r.draw(p, r.default_camera(p, static_cast<float>(w) / h), 0.0, target);
    return target.read_pixels();
}

double mean_abs_diff(const Image& a, const Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        if (i % 4 != 3) sum += std::abs(static_cast<int>(a.rgba[i]) - static_cast<int>(b.rgba[i]));
    return sum / (static_cast<double>(a.rgba.size()) * 0.75);
}

FurParams calm(Lighting lighting) {
    FurParams p;
    p.wind_strength = 0;
    p.gravity = 0;
    p.lighting = static_cast<int>(lighting);
    return p;
}

// Every Kajiya-Kay setting moved well away from its default.
FurParams with_other_kajiya_kay_settings(FurParams p) {
    p.primary_shift = -0.4f;
    p.secondary_shift = 0.4f;
    p.primary_gloss = 8.0f;
    p.secondary_gloss = 128.0f;
    p.primary_strength = 1.2f;
    p.secondary_strength = 1.2f;
    return p;
}

}  // namespace

TEST(Lighting, BlinnPhongIsTheDefaultAndIgnoresTheKajiyaKaySettings) {
    EXPECT_EQ(FurParams{}.lighting, static_cast<int>(Lighting::blinn_phong));
    EXPECT_NE(variant_defines(FurParams{}).find("#define FURLAB_LIGHTING 0\n"), std::string::npos);
    for (Pattern pattern : {Pattern::seed, Pattern::strands}) {
        FurParams p = calm(Lighting::blinn_phong);
        p.pattern = static_cast<int>(pattern);
        EXPECT_EQ(render(p, 160, 120).rgba, render(with_other_kajiya_kay_settings(p), 160, 120).rgba)
            << "pattern " << static_cast<int>(pattern);
    }
}

TEST(Lighting, KajiyaKayLooksDifferent) {
    for (Pattern pattern : {Pattern::seed, Pattern::strands}) {
        FurParams bp = calm(Lighting::blinn_phong), kk = calm(Lighting::kajiya_kay);
        bp.pattern = kk.pattern = static_cast<int>(pattern);
        // Measured 3.9 (seed) and 3.4 (strands) levels of 255.
        EXPECT_GT(mean_abs_diff(render(bp, 160, 120), render(kk, 160, 120)), 1.0) << static_cast<int>(pattern);
    }
}

TEST(Lighting, EveryKajiyaKaySettingChangesThePicture) {
    const FurParams base = calm(Lighting::kajiya_kay);
    const FurParams other = with_other_kajiya_kay_settings(base);
    const Image ref = render(base, 160, 120);
    struct Knob {
        const char* name;
        float FurParams::* member;
    };
    for (Knob k : {Knob{"primary_shift", &FurParams::primary_shift}, Knob{"secondary_shift", &FurParams::secondary_shift},
                   Knob{"primary_gloss", &FurParams::primary_gloss}, Knob{"secondary_gloss", &FurParams::secondary_gloss},
                   Knob{"primary_strength", &FurParams::primary_strength},
                   Knob{"secondary_strength", &FurParams::secondary_strength}}) {
        FurParams p = base;
        p.*k.member = other.*k.member;
        EXPECT_GT(mean_abs_diff(ref, render(p, 160, 120)), 0.05) << k.name;
    }
}
