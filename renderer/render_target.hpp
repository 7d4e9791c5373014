// render_target.hpp: an offscreen framebuffer (RGBA colour texture + 24-bit depth)
// that the renderer draws into, and its readback to CPU pixels. The same target
// serves headless rendering, the tests, and later the editor's preview.
#pragma once

#include "assets/image.hpp"
#include "renderer/gl_handles.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace furlab {

// Bits per colour channel. 16 keeps the rounding of many blended layers out of the
// image (the anti-aliased scene: 30 shells rounded to 8 bits each add a noise that
// the 16-sample reference averages away); unorm, not half float, because 16F shifts
// colours such as 0.1 by half a step of the 8-bit output. Half float holds the
// linear lighting space's frame: light above 1 for the tone curve, and the dark
// values that 8 or 16 unorm bits would band once sRGB-encoded.
enum class ColorDepth { bits8, bits16, half_float };

class RenderTarget {
public:
    RenderTarget() = default;
    // Allocates the attachments; false with `error` if the framebuffer is incomplete.
    bool create(int width, int height, std::string& error, ColorDepth depth = ColorDepth::bits8);
    int width() const { return width_; }
    ColorDepth color_depth() const { return depth_bits_; }
    int height() const { return height_; }
    GLuint framebuffer() const { return fbo_.get(); }
    GLuint color_texture() const { return color_.get(); }
    void bind() const;
    Image read_pixels() const;

private:
    int width_ = 0, height_ = 0;
    ColorDepth depth_bits_ = ColorDepth::bits8;
    gl::Framebuffer fbo_;
    gl::Texture color_;
    gl::Renderbuffer depth_;
};

}  // namespace furlab
