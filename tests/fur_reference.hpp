// fur_reference.hpp: the seed's fur function written again on the CPU, straight from
// the report, as the reference the shader is compared against pixel by pixel. Like
// the shader, the s term uses f rounded to a whole multiple of pi (so the pattern
// wraps with period 1 in s); written out again here rather than taken from the
// renderer, so a change to either side shows.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace furlab::test {

inline float wrapped_frequency(float f) {
    const float pi = std::numbers::pi_v<float>;
    return pi * std::max(1.0f, std::round(f / pi));
}

inline float seed_value(float s, float t, float f) {
    return std::abs(std::sin(wrapped_frequency(f) * 2.0f * s) + std::sin(f * t));
}

// alpha = smoothstep(threshold, sharpness * threshold, value / sqrt(f)), with
// threshold = (2 / sqrt(f)) * ((layer - 1) / N) at density 1; density d scales the
// uncovered part: threshold = (2 / sqrt(f)) * (1 - d (1 - (layer - 1) / N)).
inline float seed_alpha(float s, float t, float f, float sharpness, float layer, float shells, float density = 1.0f) {
    float h = (layer - 1.0f) / shells;
    float threshold = (2.0f / std::sqrt(f)) * (1.0f - density * (1.0f - h));
    float upper = sharpness * threshold;
    float x = seed_value(s, t, f) / std::sqrt(f);
    if (upper <= threshold) return x >= threshold ? 1.0f : 0.0f;
    float k = std::clamp((x - threshold) / (upper - threshold), 0.0f, 1.0f);
    return k * k * (3.0f - 2.0f * k);
}

}  // namespace furlab::test
