// fur_function_gltest.cpp: the shader's fur function against the CPU reference. One
// shell on a screen-filling quad with known texture coordinates, blending off, so the
// alpha the shader wrote can be compared pixel by pixel with the seed's formula over a
// sweep of frequency, sharpness, layer and density.
#include "tests/fur_reference.hpp"
#include "tests/gl_environment.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace furlab;

namespace {

constexpr int kSize = 96;

// A quad covering clip space whose texture coordinates run over [s0, s0+span] x
// [t0, t0+span]; pixel (x, y) centre then has s = s0 + span * (x + 0.5) / kSize.
Mesh uv_quad(float s0, float t0, float span) {
    Mesh m;
    m.name = "quad";
    glm::vec3 n(0, 0, 1);
    glm::vec4 tan(1, 0, 0, 1);
    m.vertices = {{{-1, -1, 0}, n, tan, {s0, t0}},
                  {{1, -1, 0}, n, tan, {s0 + span, t0}},
                  {{1, 1, 0}, n, tan, {s0 + span, t0 + span}},
                  {{-1, 1, 0}, n, tan, {s0, t0 + span}}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

struct AlphaError {
    float max_error = 0;
    double mean_error = 0;
    int mean_alpha_255 = 0;
};

// The seed's function alone: no noise, no band-limiting, no bending (the quad must
// stay where its texture coordinates say).
FurParams seed_only() {
    FurParams p;
    p.wind_strength = 0.0f;
    p.gravity = 0.0f;
    p.length = 0.0f;
    p.noise_distortion = 0.0f;
    p.noise_frequency_variation = 0.0f;
    p.antialias = false;
    return p;
}

AlphaError compare(const FurParams& params, int layer, float s0, float t0, float span) {
    RenderTarget target;
    std::string err;
    EXPECT_TRUE(target.create(kSize, kSize, err)) << err;
    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GpuMesh quad(uv_quad(s0, t0, span));
    test::renderer().draw_layers(quad, params, glm::mat4(1.0f), glm::vec3(0, 0, 2), layer, 1, false);
    Image img = target.read_pixels();
    AlphaError e;
    double sum_alpha = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            // read_pixels puts the top row first; GL's row 0 (t0) is the bottom one.
            float s = s0 + span * (x + 0.5f) / kSize;
            float t = t0 + span * (kSize - 1 - y + 0.5f) / kSize;
            float expected = test::seed_alpha(s, t, params.frequency, params.sharpness, static_cast<float>(layer),
                                              static_cast<float>(params.shells), params.density);
            float got = img.at(x, y)[3] / 255.0f;
            float d = std::abs(got - expected);
            e.max_error = std::max(e.max_error, d);
            e.mean_error += d;
            sum_alpha += got;
        }
    e.mean_error /= kSize * kSize;
    e.mean_alpha_255 = static_cast<int>(255 * sum_alpha / (kSize * kSize));
    return e;
}

}  // namespace

TEST(FurFunction, MatchesCpuReferenceOverSweep) {
    FurParams p = seed_only();
    p.shells = 30;
    for (float f : {10.0f, 40.0f, 250.0f, 1000.0f})
        for (float sharpness : {1.05f, 1.4f, 2.5f})
            for (int layer : {1, 2, 8, 15, 29, 30}) {
                p.frequency = f;
                p.sharpness = sharpness;
                // A few periods of the pattern in view, whatever the frequency.
                float span = 12.0f / f;
                AlphaError e = compare(p, layer, 0.013f, 0.027f, span);
                EXPECT_LE(e.max_error, 2.0f / 255.0f)
                    << "f=" << f << " sharpness=" << sharpness << " layer=" << layer << " mean=" << e.mean_error;
            }
}

TEST(FurFunction, DensityMatchesReferenceAndThinsStrands) {
    FurParams p = seed_only();
    p.frequency = 100.0f;
    int previous = 256;
    for (float density : {1.0f, 0.7f, 0.4f, 0.1f}) {
        p.density = density;
        AlphaError e = compare(p, 5, 0.0f, 0.0f, 0.12f);
        EXPECT_LE(e.max_error, 2.0f / 255.0f) << "density " << density;
        EXPECT_LT(e.mean_alpha_255, previous) << "lower density must cover less";
        previous = e.mean_alpha_255;
    }
}

TEST(FurFunction, FirstShellIsFullyCoveredAtSeedDensity) {
    // threshold 0 at layer 1: smoothstep(0, 0, x) is undefined in GLSL; the shader must
    // give 1 everywhere, as the seed's image shows a closed base layer.
    FurParams p = seed_only();
    AlphaError e = compare(p, 1, 0.1f, 0.2f, 0.05f);
    EXPECT_EQ(e.mean_alpha_255, 255);
}
