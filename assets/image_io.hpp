// image_io.hpp: image files for Image. Writing (PNG) is atomic (temporary file in the
// same folder, synced, renamed over the target), so a render or screenshot interrupted
// midway never leaves a truncated PNG where a good one was. Reading (PNG, JPEG: the
// maps) takes the bytes through io/file_read and decodes them from memory with
// stb_image, whose one implementation is compiled in image_io.cpp.
#pragma once

#include "assets/image.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furlab {

// The largest image read (maps, model textures, thumbnails), judged from its header
// before it is decoded: at most this on a side and kMaxImagePixels in all, and at
// most the GL's texture size once a context has said it (set_max_image_side).
inline constexpr int kMaxImageSide = 8192;
inline constexpr long long kMaxImagePixels = 64ll << 20;
void set_max_image_side(int side);
// Why an image of that size is refused ("is 16384x16384 pixels; furlab reads ..."),
// empty when it is not.
std::string image_size_refusal(int width, int height);

// Writes `img` as an 8-bit RGBA PNG; false with `error` ("path: reason").
bool write_png(const std::string& path, const Image& img, std::string& error);

// Reads any PNG into RGBA; nullopt with `error` on failure (used by tests and tools).
std::optional<Image> read_png(const std::string& path, std::string& error);

// Reads a PNG or JPEG file into RGBA (rows top first); nullopt with `error` =
// "FILE: what is wrong" (missing, not a regular file, too large, not an image).
std::optional<Image> read_image(const std::string& path, std::string& error);
// Decodes PNG or JPEG bytes (an embedded texture); `name` prefixes the error.
std::optional<Image> decode_image(std::string_view bytes, const std::string& name, std::string& error);

// A linear-light RGB image (rows top first, three floats a pixel): a Radiance .hdr
// environment as decoded.
struct FloatImage {
    int width = 0, height = 0;
    std::vector<float> rgb;
};
// Reads a Radiance RGBE (.hdr) file, with the images' size limits judged from its
// header; nullopt with `error` ("FILE: what is wrong").
std::optional<FloatImage> read_hdr(const std::string& path, std::string& error);
// Writes `img` as a Radiance .hdr file, atomically (tests make their environments).
bool write_hdr(const std::string& path, const FloatImage& img, std::string& error);

}  // namespace furlab
