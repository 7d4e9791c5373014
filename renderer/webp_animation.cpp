// webp_animation.cpp: WebPAnimEncoder frame by frame, assembled and written atomically
// (see header).
#include "renderer/webp_animation.hpp"

#include "io/atomic_file.hpp"
#include "io/file_read.hpp"

#include <webp/demux.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include <cmath>

namespace furlab {

struct WebPAnimation::Encoder {
    WebPAnimEncoder* enc = nullptr;
    ~Encoder() {
        if (enc) WebPAnimEncoderDelete(enc);
    }
};

WebPAnimation::WebPAnimation(int width, int height, double fps, float quality)
    : enc_(std::make_unique<Encoder>()), width_(width), height_(height), fps_(fps), quality_(quality) {
    WebPAnimEncoderOptions options;
    if (!WebPAnimEncoderOptionsInit(&options)) return;
    options.anim_params.loop_count = 0;  // forever
    options.anim_params.bgcolor = 0xff000000;
    enc_->enc = WebPAnimEncoderNew(width, height, &options);
}

WebPAnimation::~WebPAnimation() = default;

namespace {

// Frame i starts at this many milliseconds (rounded from i / fps, so that the
// durations add up to the whole length rather than drifting by a rounding each).
int timestamp_ms(int frame, double fps) { return static_cast<int>(std::lround(1000.0 * frame / fps)); }

}  // namespace

bool WebPAnimation::add(const Image& frame, std::string& error) {
    if (!enc_->enc) {
        error = "cannot start a WebP animation (libwebp version mismatch or out of memory)";
        return false;
    }
    if (frame.width != width_ || frame.height != height_) {
        error = "frame " + std::to_string(frames_) + " is " + std::to_string(frame.width) + "x" +
                std::to_string(frame.height) + ", the animation " + std::to_string(width_) + "x" +
                std::to_string(height_);
        return false;
    }
    WebPConfig config;
    WebPPicture pic;
    if (!WebPConfigInit(&config) || !WebPPictureInit(&pic)) {
        error = "libwebp version mismatch";
        return false;
    }
    config.lossless = quality_ >= 100.0f ? 1 : 0;
    config.quality = quality_ >= 100.0f ? 70.0f : quality_;  // lossless: effort, not loss
    pic.use_argb = 1;
    pic.width = width_;
    pic.height = height_;
    if (!WebPPictureImportRGBA(&pic, frame.rgba.data(), width_ * 4)) {
        WebPPictureFree(&pic);
        error = "out of memory importing frame " + std::to_string(frames_);
        return false;
    }
    const bool ok = WebPAnimEncoderAdd(enc_->enc, &pic, timestamp_ms(frames_, fps_), &config) != 0;
    WebPPictureFree(&pic);
    if (!ok) {
        error = std::string("WebP encoding failed: ") + WebPAnimEncoderGetError(enc_->enc);
        return false;
    }
    ++frames_;
    return true;
}

bool WebPAnimation::finish(const std::string& path, std::string& error) {
    if (!enc_->enc || frames_ == 0) {
        error = path + ": no frames to write";
        return false;
    }
    // The end of the last frame: its duration.
    WebPAnimEncoderAdd(enc_->enc, nullptr, timestamp_ms(frames_, fps_), nullptr);
    WebPData data;
    WebPDataInit(&data);
    if (!WebPAnimEncoderAssemble(enc_->enc, &data)) {
        error = path + ": WebP assembly failed: " + WebPAnimEncoderGetError(enc_->enc);
        WebPDataClear(&data);
        return false;
    }
    const bool ok = write_file_atomically(
        path, std::string_view(reinterpret_cast<const char*>(data.bytes), data.size), error);
    WebPDataClear(&data);
    return ok;
}

bool webp_animation_info(const std::string& path, int& frames, int& width, int& height, int& loops,
                         std::string& error) {
    auto bytes = read_file(path, 1u << 30, error);
    if (!bytes) return false;
    WebPData data{reinterpret_cast<const uint8_t*>(bytes->data()), bytes->size()};
    WebPDemuxer* demux = WebPDemux(&data);
    if (!demux) {
        error = path + ": not a WebP file";
        return false;
    }
    frames = static_cast<int>(WebPDemuxGetI(demux, WEBP_FF_FRAME_COUNT));
    width = static_cast<int>(WebPDemuxGetI(demux, WEBP_FF_CANVAS_WIDTH));
    height = static_cast<int>(WebPDemuxGetI(demux, WEBP_FF_CANVAS_HEIGHT));
    loops = static_cast<int>(WebPDemuxGetI(demux, WEBP_FF_LOOP_COUNT));
    WebPDemuxDelete(demux);
    return true;
}

}  // namespace furlab
