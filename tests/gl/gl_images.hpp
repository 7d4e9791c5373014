// gl_images.hpp: the GL tests' frames: one frame drawn by the shared renderer (or
// another one) into an offscreen target and read back, the default camera for a size,
// and the mean difference of two frames' colour channels. Shared by the GL test
// files; not a test itself. The supersampled reference is supersample.hpp's.
#pragma once

#include "renderer/render_target.hpp"
#include "tests/gl/gl_environment.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace furlab::test {

inline Camera default_camera(const Look& p, int w, int h) {
    assets().prepare(p);
    return renderer().default_camera(p, static_cast<float>(w) / static_cast<float>(h));
}

// The frame of `p` seen by `cam`, w x h, at `time`; a failed expectation where the
// target cannot be made.
inline Image render_image(const Look& p, const Camera& cam, int w, int h, double time = 0.0,
                          Renderer* r = nullptr) {
    RenderTarget target;
    std::string err;
    EXPECT_TRUE(target.create(w, h, err)) << err;
    assets().prepare(p);  // its model and maps, as the editor and the commands do
    (r ? *r : renderer()).draw(p, cam, time, target);
    return target.read_pixels();
}

// Over the colour channels (alpha is 255 everywhere), of 255.
inline double mean_abs_diff(const Image& a, const Image& b) {
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        sum += std::abs(static_cast<int>(a.rgba[i]) - static_cast<int>(b.rgba[i]));
        ++n;
    }
    return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace furlab::test
