// coverage.cpp: sub-pixel tables (see header).
#include "geometry/coverage.hpp"

#include "params/strand_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace furlab {
namespace {

constexpr int kBins = 256;

float smoothstep_safe(float e0, float e1, float x) {
    if (e1 <= e0) return x >= e0 ? 1.0f : 0.0f;
    float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

}  // namespace

const std::vector<float>& value_distribution() {
    static const std::vector<float> dist = [] {
        constexpr int kGrid = 1024;
        std::vector<float> d(kBins, 0.0f);
        const double step = 2.0 * std::numbers::pi / kGrid;
        for (int i = 0; i < kGrid; ++i)
            for (int j = 0; j < kGrid; ++j) {
                double u = std::abs(std::sin((i + 0.5) * step) + std::sin((j + 0.5) * step)) / 2.0;
                d[static_cast<size_t>(std::min(static_cast<int>(u * kBins), kBins - 1))] += 1.0f;
            }
        for (float& v : d) v /= static_cast<float>(kGrid) * kGrid;
        return d;
    }();
    return dist;
}

namespace {

// The strands pattern (shaders/strands.glsl): one strand a cell, of length
// L = 1 - v u (u uniform) times the reach, radius thickness (1 - taper h / top). The
// layer at height h = k/N covers, on average, the strands' disc areas E[pi R^2] of
// each cell; overlapping discs count once: 1 - exp(-area) for jittered roots (as if
// scattered at random), the area itself on a lattice (no overlap below radius 0.5).
// The strands of a layer lie (nearly) over those of the layer below, so the stack
// from layer k up is as opaque as layer k alone.
SubpixelTables strand_tables(const Look& p) {
    const Coat& c = p.coats[0];
    const int n = std::max(1, p.view.shells);
    const float reach = strand_grid(p).reach;
    SubpixelTables t;
    t.layer_alpha.assign(static_cast<size_t>(n), 0.0f);
    t.layer_mean.assign(static_cast<size_t>(n), 0.0f);
    constexpr int kLengths = 64;
    float above = 0.0f;
    for (int k = n; k >= 1; --k) {
        float h = static_cast<float>(k) / static_cast<float>(n), area = 0.0f;
        for (int i = 0; i < kLengths; ++i) {
            float top = (1.0f - c.length_variation * (static_cast<float>(i) + 0.5f) / kLengths) * reach;
            if (h > top) continue;
            float r = c.thickness * (1.0f - c.taper * h / top);
            area += std::numbers::pi_v<float> * r * r / kLengths;
        }
        float cover = c.strand_jitter * (1.0f - std::exp(-area)) + (1.0f - c.strand_jitter) * std::min(area, 1.0f);
        t.layer_mean[static_cast<size_t>(k - 1)] = cover;
        t.layer_alpha[static_cast<size_t>(k - 1)] = std::clamp((cover - above) / std::max(1.0f - above, 1e-4f), 0.0f, 1.0f);
        above = std::max(above, cover);
    }
    // Mean of 1 / |N - k lean| over a disc, lean = offset / radius (strands.glsl):
    // 2 (sqrt(1 + k^2) - 1) / k^2.
    const float k2 = c.normal_tilt * c.normal_tilt;
    t.tilt_spread = k2 > 1e-6f ? 2.0f * (std::sqrt(1.0f + k2) - 1.0f) / k2 : 1.0f;
    return t;
}

}  // namespace

SubpixelTables subpixel_tables(const Look& p) {
    const Coat& c = p.coats[0];
    if (c.pattern == Pattern::strands) return strand_tables(p);
    const std::vector<float>& dist = value_distribution();
    const int n = std::max(1, p.view.shells);
    SubpixelTables t;
    t.layer_alpha.assign(static_cast<size_t>(n), 0.0f);
    t.layer_mean.assign(static_cast<size_t>(n), 0.0f);
    // transparency[b]: product of (1 - alpha_j) for j above the current layer, per bin.
    std::vector<float> transparency(kBins, 1.0f);
    float stack_above = 0.0f;  // T_k+1
    for (int k = n; k >= 1; --k) {
        float h = static_cast<float>(k - 1) / static_cast<float>(n);
        float tau = 1.0f - c.density * (1.0f - h);  // as fur_threshold() in fur.glsl
        float stack = 0.0f, mean = 0.0f;
        for (int b = 0; b < kBins; ++b) {
            float u = (static_cast<float>(b) + 0.5f) / kBins;
            float alpha = smoothstep_safe(tau, c.sharpness * tau, u);
            transparency[static_cast<size_t>(b)] *= 1.0f - alpha;
            stack += dist[static_cast<size_t>(b)] * (1.0f - transparency[static_cast<size_t>(b)]);
            mean += dist[static_cast<size_t>(b)] * alpha;
        }
        t.layer_mean[static_cast<size_t>(k - 1)] = mean;
        float open = 1.0f - stack_above;
        t.layer_alpha[static_cast<size_t>(k - 1)] = open > 1e-4f ? std::clamp((stack - stack_above) / open, 0.0f, 1.0f) : stack;
        stack_above = stack;
    }
    // Mean of 1 / |N - k lean| with lean = (cos A, cos B / 2), as fur_lean() in fur.glsl.
    constexpr int kGrid = 64;
    double sum = 0;
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            double a = 2 * std::numbers::pi * (i + 0.5) / kGrid, b = 2 * std::numbers::pi * (j + 0.5) / kGrid;
            double lx = c.normal_tilt * std::cos(a), ly = c.normal_tilt * 0.5 * std::cos(b);
            sum += 1.0 / std::sqrt(1.0 + lx * lx + ly * ly);
        }
    t.tilt_spread = static_cast<float>(sum / (kGrid * kGrid));
    return t;
}

}  // namespace furlab
