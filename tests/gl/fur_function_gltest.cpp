// fur_function_gltest.cpp: the shader's fur function against the CPU reference. One
// shell on a screen-filling quad with known texture coordinates, blending off, so the
// alpha the shader wrote can be compared pixel by pixel with the seed's formula over a
// sweep of frequency, sharpness, layer and density.
#include "tests/fur_reference.hpp"
#include "tests/gl/gl_environment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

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
Look seed_only() {
    Look p;
    p.motion.wind_strength = 0.0f;
    p.motion.gravity = 0.0f;
    p.coats[0].length = 0.0f;
    p.coats[0].noise_distortion = 0.0f;
    p.coats[0].noise_frequency_variation = 0.0f;
    p.view.antialias = false;
    return p;
}

AlphaError compare(const Look& params, int layer, float s0, float t0, float span) {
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
            float expected = test::seed_alpha(s, t, params.coats[0].frequency, params.coats[0].sharpness, static_cast<float>(layer),
                                              static_cast<float>(params.view.shells), params.coats[0].density);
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
    Look p = seed_only();
    p.view.shells = 30;
    for (float f : {10.0f, 40.0f, 250.0f, 1000.0f})
        for (float sharpness : {1.05f, 1.4f, 2.5f})
            for (int layer : {1, 2, 8, 15, 29, 30}) {
                p.coats[0].frequency = f;
                p.coats[0].sharpness = sharpness;
                // A few periods of the pattern in view, whatever the frequency.
                float span = 12.0f / f;
                AlphaError e = compare(p, layer, 0.013f, 0.027f, span);
                EXPECT_LE(e.max_error, 2.0f / 255.0f)
                    << "f=" << f << " sharpness=" << sharpness << " layer=" << layer << " mean=" << e.mean_error;
            }
}

TEST(FurFunction, DensityMatchesReferenceAndThinsStrands) {
    Look p = seed_only();
    p.coats[0].frequency = 100.0f;
    int previous = 256;
    for (float density : {1.0f, 0.7f, 0.4f, 0.1f}) {
        p.coats[0].density = density;
        AlphaError e = compare(p, 5, 0.0f, 0.0f, 0.12f);
        EXPECT_LE(e.max_error, 2.0f / 255.0f) << "density " << density;
        EXPECT_LT(e.mean_alpha_255, previous) << "lower density must cover less";
        previous = e.mean_alpha_255;
    }
}

TEST(FurFunction, FirstShellIsFullyCoveredAtSeedDensity) {
    // threshold 0 at layer 1: smoothstep(0, 0, x) is undefined in GLSL; the shader must
    // give 1 everywhere, as the seed's image shows a closed base layer.
    Look p = seed_only();
    AlphaError e = compare(p, 1, 0.1f, 0.2f, 0.05f);
    EXPECT_EQ(e.mean_alpha_255, 255);
}

TEST(FurFunction, FastSineOfTheTapsIsWithinItsBound) {
    // fur_fast_sin (fur.glsl) replaces sin in the anti-aliasing taps. The real shader
    // source evaluates it, one phase a pixel, over the phases the taps see (a
    // frequency of 2000 over a unit of texture space reaches about 4000 radians);
    // the 16-bit target holds (sin + 1) / 2 to 1/65535, read back as floats.
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("furlab-fastsin-" + std::to_string(::getpid()));
    // The probe sits in a copy of the shader folder: includes never leave their folder.
    fs::remove_all(dir);
    fs::copy(test::renderer().shader_dir(), dir, fs::copy_options::recursive);
    const std::string fur = "fur.glsl";
    constexpr int kW = 512, kH = 250;  // 128000 phases, -4000 to 4000 in steps of 1/16 (exact in float)
    std::ofstream(dir / "probe.vert")
        << "#version 330 core\nvoid main() {\n"
        << "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
        << "  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";
    std::ofstream(dir / "probe.frag")
        << "#version 330 core\n#include \"" << fur << "\"\nout vec4 c;\n"
        << "void main() { float i = floor(gl_FragCoord.x) + " << kW << ".0 * floor(gl_FragCoord.y);\n"
        << "  c = vec4(0.5 + 0.5 * fur_fast_sin(-4000.0 + 0.0625 * i), 0.0, 0.0, 1.0); }\n";
    std::vector<ShaderDiagnostic> diags;
    ShaderProgram prog = ShaderProgram::from_files(dir / "probe.vert", dir / "probe.frag", diags, {},
                                                   variant_defines(Look{}));
    fs::remove_all(dir);
    ASSERT_TRUE(prog) << (diags.empty() ? "" : diags[0].to_string());
    RenderTarget target;
    std::string err;
    ASSERT_TRUE(target.create(kW, kH, err, ColorDepth::bits16)) << err;
    target.bind();
    glViewport(0, 0, kW, kH);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(prog.id());
    gl::VertexArray vao = gl::make_vertex_array();
    glBindVertexArray(vao.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    std::vector<float> px(static_cast<size_t>(kW) * kH * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, kW, kH, GL_RGBA, GL_FLOAT, px.data());
    double worst = 0;
    for (int i = 0; i < kW * kH; ++i) {
        double x = -4000.0 + 0.0625 * i;
        worst = std::max(worst, std::abs((2.0 * px[4 * static_cast<size_t>(i)] - 1.0) - std::sin(x)));
    }
    // 1.1e-3 is the approximation's own error; the rest is float phase reduction.
    EXPECT_LT(worst, 1.5e-3);
    EXPECT_GT(worst, 2e-4) << "the exact sin, not the approximation, was evaluated";
}
