// image_io.cpp: PNG encode and PNG/JPEG decode through stb (the one place stb's
// implementation is compiled), and Radiance .hdr decode for environments, with an atomic file write. stb never opens a file
// here: the bytes come through io/file_read.
#include "assets/image_io.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_HDR  // the environments' panoramas (read_hdr); maps refuse them
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#include <stb_image.h>
#include <stb_image_write.h>
#pragma GCC diagnostic pop

#include "io/atomic_file.hpp"
#include "io/file_read.hpp"

#include <algorithm>
#include <climits>
#include <vector>

namespace furlab {
namespace {

void append_bytes(void* ctx, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(ctx);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

// "NAME: not a WHAT image furlab can read (stb's reason)": every decoder's refusal.
std::string unreadable(const std::string& name, const char* what, const char* why) {
    return name + ": not a " + what + " image furlab can read" + (why && *why ? std::string(" (") + why + ")" : "");
}

int& max_side() {
    static int side = kMaxImageSide;
    return side;
}

}  // namespace

void set_max_image_side(int side) { max_side() = std::clamp(side, 1, kMaxImageSide); }

std::string image_size_refusal(int width, int height) {
    const long long pixels = static_cast<long long>(width) * height;
    if (width < 1 || height < 1) return "has no pixels (" + std::to_string(width) + "x" + std::to_string(height) + ")";
    if (width > max_side() || height > max_side() || pixels > kMaxImagePixels)
        return "is " + std::to_string(width) + "x" + std::to_string(height) + " pixels; furlab reads images of at most " +
               std::to_string(max_side()) + "x" + std::to_string(max_side()) + " and " +
               std::to_string(kMaxImagePixels >> 20) + " Mpixels";
    return {};
}

bool write_png(const std::string& path, const Image& img, std::string& error) {
    std::vector<uint8_t> bytes;
    if (img.width < 1 || img.height < 1 ||
        !stbi_write_png_to_func(append_bytes, &bytes, img.width, img.height, 4, img.rgba.data(), img.width * 4)) {
        error = path + ": PNG encoding failed";
        return false;
    }
    return write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                                 error);
}

std::optional<Image> read_png(const std::string& path, std::string& error) { return read_image(path, error); }

std::optional<Image> read_image(const std::string& path, std::string& error) {
    std::optional<std::string> bytes = read_file(path, kMaxImageBytes, error);
    if (!bytes) return std::nullopt;
    return decode_image(*bytes, path, error);
}

std::optional<Image> decode_image(std::string_view bytes, const std::string& name, std::string& error) {
    if (bytes.empty()) {
        error = name + ": is empty";
        return std::nullopt;
    }
    if (bytes.size() > static_cast<size_t>(INT_MAX)) {
        error = name + ": too large to decode";
        return std::nullopt;
    }
    int w = 0, h = 0, comp = 0;
    // An .hdr panorama is an environment's (read_hdr), not a map's.
    if (stbi_is_hdr_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()))) {
        error = name + ": a Radiance .hdr image; maps are PNG or JPEG (an .hdr file is an environment)";
        return std::nullopt;
    }
    // The size from the header first: a 261 KB PNG can declare 16384x16384, which
    // decoded is a gigabyte before anyone has looked at it.
    if (!stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &w,
                               &h, &comp)) {
        const char* why = stbi_failure_reason();
        error = unreadable(name, "PNG or JPEG", why);
        return std::nullopt;
    }
    if (std::string why = image_size_refusal(w, h); !why.empty()) {
        error = name + ": " + why;
        return std::nullopt;
    }
    unsigned char* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                                static_cast<int>(bytes.size()), &w, &h, &comp, 4);
    if (!data) {
        const char* why = stbi_failure_reason();
        error = unreadable(name, "PNG or JPEG", why);
        return std::nullopt;
    }
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + static_cast<size_t>(w) * h * 4);
    stbi_image_free(data);
    return img;
}

std::optional<FloatImage> read_hdr(const std::string& path, std::string& error) {
    std::optional<std::string> bytes = read_file(path, kMaxImageBytes, error);
    if (!bytes) return std::nullopt;
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes->data());
    const int size = static_cast<int>(std::min<size_t>(bytes->size(), INT_MAX));
    int w = 0, h = 0, comp = 0;
    if (bytes->empty() || !stbi_is_hdr_from_memory(data, size) || !stbi_info_from_memory(data, size, &w, &h, &comp)) {
        const char* why = bytes->empty() ? "it is empty" : stbi_failure_reason();
        error = unreadable(path, "Radiance .hdr", why);
        return std::nullopt;
    }
    if (std::string why = image_size_refusal(w, h); !why.empty()) {
        error = path + ": " + why;
        return std::nullopt;
    }
    float* pixels = stbi_loadf_from_memory(data, size, &w, &h, &comp, 3);
    if (!pixels) {
        const char* why = stbi_failure_reason();
        error = unreadable(path, "Radiance .hdr", why);
        return std::nullopt;
    }
    FloatImage img;
    img.width = w;
    img.height = h;
    img.rgb.assign(pixels, pixels + static_cast<size_t>(w) * h * 3);
    stbi_image_free(pixels);
    return img;
}

bool write_hdr(const std::string& path, const FloatImage& img, std::string& error) {
    std::vector<uint8_t> bytes;
    if (img.width < 1 || img.height < 1 || img.rgb.size() != static_cast<size_t>(img.width) * img.height * 3 ||
        !stbi_write_hdr_to_func(append_bytes, &bytes, img.width, img.height, 3, img.rgb.data())) {
        error = path + ": cannot encode the image as .hdr";
        return false;
    }
    return write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                                 error);
}

}  // namespace furlab
