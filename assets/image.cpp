// image.cpp: the row flip of an Image (see header).
#include "assets/image.hpp"

#include <algorithm>
#include <cstddef>

namespace furlab {

void flip_rows(Image& img) {
    const size_t stride = static_cast<size_t>(img.width) * 4;
    for (int y = 0; y < img.height / 2; ++y)
        std::swap_ranges(img.rgba.begin() + y * stride, img.rgba.begin() + (y + 1) * stride,
                         img.rgba.begin() + (img.height - 1 - y) * stride);
}

}  // namespace furlab
