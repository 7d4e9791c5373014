// webp_animation.hpp: an animated WebP built frame by frame with libwebp's animation
// encoder (WebPAnimEncoder), looping forever, each frame shown for 1/fps s. Frames
// are encoded as they are added, so a long turntable never holds all its images;
// finish() assembles the file and writes it through the one atomic writer, so an
// export stopped midway leaves no partial .webp. Lossless by default (fur is full
// of fine detail that lossy WebP smears); `quality` below 100 is lossy.
// It knows nothing of rendering or of the command line.
#pragma once

#include "renderer/render_target.hpp"

#include <memory>
#include <string>

namespace furlab {

class WebPAnimation {
public:
    WebPAnimation(int width, int height, double fps, float quality = 100.0f);
    ~WebPAnimation();
    WebPAnimation(const WebPAnimation&) = delete;
    WebPAnimation& operator=(const WebPAnimation&) = delete;

    // Encodes the next frame (its size must be the animation's); false with `error`.
    bool add(const Image& frame, std::string& error);
    // Assembles the animation and writes it to `path` atomically; false with `error`.
    bool finish(const std::string& path, std::string& error);
    int frames() const { return frames_; }

private:
    struct Encoder;
    std::unique_ptr<Encoder> enc_;
    int width_, height_;
    double fps_;
    float quality_;
    int frames_ = 0;
};

// The frame count and canvas size of an animated WebP file, decoded with libwebp's
// demux API (tests and `furlab` checks use it); false with `error`.
bool webp_animation_info(const std::string& path, int& frames, int& width, int& height, int& loops,
                         std::string& error);

}  // namespace furlab
