// supersample.hpp: the anti-aliasing tests' reference filter: a frame rendered at
// `scale` times the width and height, box-filtered down (scale^2 samples a pixel,
// rounded). Shared by antialias_gltest.cpp and march_gltest.cpp; no GL of its own.
#pragma once

#include "renderer/render_target.hpp"

#include <cstddef>

namespace furlab::test {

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

}  // namespace furlab::test
