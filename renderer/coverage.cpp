// coverage.cpp: sub-pixel tables (see header).
#include "renderer/coverage.hpp"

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

SubpixelTables subpixel_tables(const FurParams& p) {
    const std::vector<float>& dist = value_distribution();
    const int n = std::max(1, p.shells);
    SubpixelTables t;
    t.layer_alpha.assign(static_cast<size_t>(n), 0.0f);
    t.layer_mean.assign(static_cast<size_t>(n), 0.0f);
    // transparency[b]: product of (1 - alpha_j) for j above the current layer, per bin.
    std::vector<float> transparency(kBins, 1.0f);
    float stack_above = 0.0f;  // T_k+1
    for (int k = n; k >= 1; --k) {
        float h = static_cast<float>(k - 1) / static_cast<float>(n);
        float tau = 1.0f - p.density * (1.0f - h);  // as fur_threshold() in fur.glsl
        float stack = 0.0f, mean = 0.0f;
        for (int b = 0; b < kBins; ++b) {
            float u = (static_cast<float>(b) + 0.5f) / kBins;
            float alpha = smoothstep_safe(tau, p.sharpness * tau, u);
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
            double lx = p.normal_tilt * std::cos(a), ly = p.normal_tilt * 0.5 * std::cos(b);
            sum += 1.0 / std::sqrt(1.0 + lx * lx + ly * ly);
        }
    t.tilt_spread = static_cast<float>(sum / (kGrid * kGrid));
    return t;
}

}  // namespace furlab
