// supersample.hpp: the anti-aliasing tests' reference filter: a frame rendered at
// `scale` times the width and height, box-filtered down (scale^2 samples a pixel,
// rounded). Shared by antialias_gltest.cpp and march_gltest.cpp; no GL of its own.
// A frame lit in linear light is averaged as light, as a screen's pixel mixes it:
// its sRGB samples decoded, averaged, encoded again.
#pragma once

#include "params/color_space.hpp"
#include "renderer/render_target.hpp"

#include <cmath>
#include <cstddef>

namespace furlab::test {

inline Image box_down_light(const Image& big, int scale) {
    Image small;
    small.width = big.width / scale;
    small.height = big.height / scale;
    small.rgba.resize(static_cast<size_t>(small.width) * small.height * 4);
    float decode[256];
    for (int i = 0; i < 256; ++i) decode[i] = srgb_to_linear(static_cast<float>(i) / 255.0f);
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x)
            for (int c = 0; c < 4; ++c) {
                float sum = 0;
                for (int j = 0; j < scale; ++j)
                    for (int i = 0; i < scale; ++i) {
                        const uint8_t v = big.at(x * scale + i, y * scale + j)[c];
                        sum += c == 3 ? static_cast<float>(v) / 255.0f : decode[v];
                    }
                const float mean = sum / static_cast<float>(scale * scale);
                const float shown = c == 3 ? mean : linear_to_srgb(mean);
                small.at(x, y)[c] = static_cast<uint8_t>(std::lround(shown * 255.0f));
            }
    return small;
}

inline Image box_down(const Image& big, int scale) {
    Image small;
    small.width = big.width / scale;
    small.height = big.height / scale;
    small.rgba.resize(static_cast<size_t>(small.width) * small.height * 4);
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x)
            for (int c = 0; c < 4; ++c) {
                int sum = 0;
                for (int j = 0; j < scale; ++j)
                    for (int i = 0; i < scale; ++i) sum += big.at(x * scale + i, y * scale + j)[c];
                small.at(x, y)[c] = static_cast<uint8_t>((sum + scale * scale / 2) / (scale * scale));
            }
    return small;
}

// The reference for a frame of `p`: averaged as light when `p` is lit in linear light.
inline Image reference_down(const Image& big, int scale, const Look& p) {
    return p.view.lighting_space == LightingSpace::linear ? box_down_light(big, scale) : box_down(big, scale);
}

}  // namespace furlab::test
