// strands_gltest.cpp: the `strands` pattern (shaders/strands.glsl) on the GPU: one
// shell on a screen-filling quad against the CPU reference (tests/strand_reference.hpp),
// no strand drawn above the height its curled path may reach, every strand setting
// changes the picture, and the strands form no lattice (the peak of a render's 2D
// spectrum over its mean, against the seed pattern's). Timing is `furlab bench`'s
// business, not a test's.
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"
#include "tests/strand_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

using namespace furlab;

namespace {

constexpr int kSize = 96;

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

// The strands alone: no noise, no bending, no band-limiting. The shells keep a length
// (the quad faces the identity camera, so its layers only move in depth): with none,
// a curled strand could not rise at all.
Look strands_only() {
    Look p;
    p.coats[0].pattern = Pattern::strands;
    p.motion.wind_strength = 0.0f;
    p.motion.gravity = 0.0f;
    p.coats[0].noise_distortion = 0.0f;
    p.coats[0].noise_frequency_variation = 0.0f;
    p.view.antialias = false;
    return p;
}

// Alpha of shell `layer` over texture square [s0, s0+span] x [t0, t0+span], top row first.
Image draw_layer(const Look& p, int layer, float s0, float t0, float span, int size = kSize) {
    RenderTarget target;
    std::string err;
    EXPECT_TRUE(target.create(size, size, err)) << err;
    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GpuMesh quad(uv_quad(s0, t0, span));
    test::renderer().draw_layers(quad, p, glm::mat4(1.0f), glm::vec3(0, 0, 2), layer, 1, false);
    return target.read_pixels();
}

struct Match {
    int wrong = 0;       // inside on one side, outside on the other, away from a rim
    int rim = 0;         // within 2e-3 cells of a rim: either answer is right
    double inside = 0;   // fraction of pixels inside a strand (GPU)
};

Match compare(const Look& p, int layer, float s0, float t0, float span) {
    Image img = draw_layer(p, layer, s0, t0, span);
    const float h = static_cast<float>(layer) / static_cast<float>(p.view.shells);
    Match m;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            float s = s0 + span * (static_cast<float>(x) + 0.5f) / kSize;
            float t = t0 + span * (static_cast<float>(kSize - 1 - y) + 0.5f) / kSize;
            float margin = test::ref_margin(p, s, t, h);
            bool got = img.at(x, y)[3] > 127;
            m.inside += got ? 1.0 : 0.0;
            if (std::abs(margin) < 2e-3f) ++m.rim;
            else if (got != (margin > 0.0f)) ++m.wrong;
        }
    m.inside /= kSize * kSize;
    return m;
}

Image render(const Look& p, int w, int h) { return test::render_image(p, test::default_camera(p, w, h), w, h); }

using test::mean_abs_diff;

// Peak magnitude of the 2D DFT of `gray` (n x n, Hann-windowed, mean removed),
// excluding the DC term and its neighbours, over the mean magnitude.
double spectral_peak_ratio(std::vector<double> gray, int n) {
    double mean = 0;
    for (double v : gray) mean += v;
    mean /= static_cast<double>(gray.size());
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            double wx = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * x / (n - 1));
            double wy = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * y / (n - 1));
            gray[static_cast<size_t>(y * n + x)] = (gray[static_cast<size_t>(y * n + x)] - mean) * wx * wy;
        }
    using C = std::complex<double>;
    std::vector<C> twiddle(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) twiddle[static_cast<size_t>(k)] = std::polar(1.0, -2 * std::numbers::pi * k / n);
    // Rows, then columns: two passes of n^3.
    std::vector<C> rows(gray.size()), full(gray.size());
    for (int y = 0; y < n; ++y)
        for (int k = 0; k < n; ++k) {
            C sum = 0;
            for (int x = 0; x < n; ++x) sum += gray[static_cast<size_t>(y * n + x)] * twiddle[static_cast<size_t>((k * x) % n)];
            rows[static_cast<size_t>(y * n + k)] = sum;
        }
    for (int kx = 0; kx < n; ++kx)
        for (int ky = 0; ky < n; ++ky) {
            C sum = 0;
            for (int y = 0; y < n; ++y) sum += rows[static_cast<size_t>(y * n + kx)] * twiddle[static_cast<size_t>((ky * y) % n)];
            full[static_cast<size_t>(ky * n + kx)] = sum;
        }
    double peak = 0, total = 0;
    int count = 0;
    for (int ky = 0; ky < n; ++ky)
        for (int kx = 0; kx < n; ++kx) {
            int fx = std::min(kx, n - kx), fy = std::min(ky, n - ky);
            if (fx <= 1 && fy <= 1) continue;  // DC and the window's leakage round it
            double a = std::abs(full[static_cast<size_t>(ky * n + kx)]);
            peak = std::max(peak, a);
            total += a;
            ++count;
        }
    return peak / (total / count);
}

}  // namespace

TEST(Strands, MatchCpuReference) {
    Look plain = strands_only();
    Look wild = strands_only();
    wild.coats[0].strand_jitter = 1.0f;
    wild.coats[0].length_variation = 0.8f;
    wild.coats[0].thickness = 0.35f;
    wild.coats[0].taper = 0.5f;
    wild.coats[0].clumping = 1.0f;
    wild.coats[0].clump_size = 3.0f;
    wild.coats[0].curl = 2.5f;
    wild.coats[0].curl_radius = 0.25f;
    wild.view.noise_seed = 77;
    Look lattice = strands_only();
    lattice.coats[0].strand_jitter = 0.0f;
    lattice.coats[0].taper = 0.0f;
    lattice.coats[0].frequency = 40.0f;
    for (const Look& p : {plain, wild, lattice}) {
        StrandGrid g = strand_grid(p);
        // About eight cells across, straddling s = 1 where the grid wraps.
        float span = 8.0f / g.cells_t;
        for (int layer : {1, 8, 15, 22}) {
            Match m = compare(p, layer, 1.0f - 0.5f * span, 0.31f, span);
            EXPECT_EQ(m.wrong, 0) << "f=" << p.coats[0].frequency << " curl=" << p.coats[0].curl << " layer=" << layer;
            EXPECT_LT(m.rim, kSize * kSize / 20) << "layer " << layer;
            if (layer <= 8) {
                EXPECT_GT(m.inside, 0.03) << "strands are drawn at layer " << layer;
            }
        }
    }
}

TEST(Strands, NoStrandAboveTheReachOfItsCurledPath) {
    Look p = strands_only();
    p.coats[0].curl = 3.0f;
    p.coats[0].curl_radius = 0.25f;
    p.coats[0].clumping = 1.0f;
    p.coats[0].length_variation = 0.0f;
    p.view.shells = 40;
    const float reach = strand_grid(p).reach;
    ASSERT_LT(reach, 0.9f) << "the curl must shorten the reach for this test to mean anything";
    const float span = 10.0f / strand_grid(p).cells_t;
    int below = static_cast<int>(std::floor(reach * p.view.shells)) - 1, above = below + 2;
    auto coverage = [&](int layer) {
        Image img = draw_layer(p, layer, 0.2f, 0.4f, span);
        int n = 0;
        for (int i = 0; i < kSize * kSize; ++i) n += img.rgba[static_cast<size_t>(i) * 4 + 3] > 0 ? 1 : 0;
        return n;
    };
    EXPECT_GT(coverage(below), 0) << "layer " << below << " of " << p.view.shells << ", reach " << reach;
    for (int layer = above; layer <= p.view.shells; ++layer) EXPECT_EQ(coverage(layer), 0) << "layer " << layer;
}

TEST(Strands, EveryStrandSettingChangesTheImage) {
    Look base;
    base.coats[0].pattern = Pattern::strands;
    base.coats[0].curl = 1.5f;  // so that curl_radius has turns to widen
    const Image reference = render(base, 320, 240);
    struct Move {
        const char* key;
        float Coat::*member;
        float value;
    };
    const Move moves[] = {
        {"strand_jitter", &Coat::strand_jitter, 0.0f},  {"length_variation", &Coat::length_variation, 0.9f},
        {"thickness", &Coat::thickness, 0.12f},         {"taper", &Coat::taper, 0.0f},
        {"clumping", &Coat::clumping, 1.0f},            {"clump_size", &Coat::clump_size, 12.0f},
        {"curl", &Coat::curl, 4.0f},                    {"curl_radius", &Coat::curl_radius, 0.25f},
        {"color_variation", &Coat::color_variation, 1.0f},
    };
    for (const Move& m : moves) {
        Look p = base;
        p.coats[0].*m.member = m.value;
        double d = mean_abs_diff(render(p, 320, 240), reference);
        std::printf("[ figures  ] %s -> %g: mean difference %.2f\n", m.key, m.value, d);
        EXPECT_GT(d, 0.3) << m.key;
    }
    Look seed = base;
    seed.coats[0].pattern = Pattern::seed;
    EXPECT_GT(mean_abs_diff(render(seed, 320, 240), reference), 1.0) << "pattern";
}

TEST(Strands, FormNoLattice) {
    constexpr int n = 128;
    auto ratio = [&](Pattern pattern) {
        Look p;  // the default look's noise and settings, unbent
        p.coats[0].pattern = pattern;
        p.motion.wind_strength = 0.0f;
        p.motion.gravity = 0.0f;
        // Twenty seed periods across the square, a middle layer.
        Image img = draw_layer(p, 10, 0.3f, 0.3f, 20.0f * 2.0f * std::numbers::pi_v<float> / p.coats[0].frequency, n);
        std::vector<double> gray(static_cast<size_t>(n) * n);
        for (int i = 0; i < n * n; ++i) gray[static_cast<size_t>(i)] = img.rgba[static_cast<size_t>(i) * 4 + 3] / 255.0;
        return spectral_peak_ratio(gray, n);
    };
    double seed = ratio(Pattern::seed), strands = ratio(Pattern::strands);
    std::printf("[ figures  ] spectral peak over mean: seed %.1f, strands %.1f\n", seed, strands);
    EXPECT_LT(strands, 0.4 * seed);
}
