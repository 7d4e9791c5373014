// image.hpp: CPU pixels, 8-bit RGBA: what image files decode to (image_io.hpp), what
// the maps are kept as (asset_cache.hpp) and what a render target reads back. No GL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace furlab {

// 8-bit RGBA pixels, top row first (as image files store them).
struct Image {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba;
    uint8_t* at(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
    const uint8_t* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// Reverses the row order in place (GL's first row is the bottom one; files want the top).
void flip_rows(Image& img);

}  // namespace furlab
