// image_io.cpp: PNG encode/decode through stb, with an atomic file write.
#include "renderer/image_io.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#include <stb_image.h>
#include <stb_image_write.h>
#pragma GCC diagnostic pop

#include "io/atomic_file.hpp"

#include <vector>

namespace furlab {
namespace {

void append_bytes(void* ctx, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(ctx);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

}  // namespace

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

std::optional<Image> read_png(const std::string& path, std::string& error) {
    int w = 0, h = 0, comp = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &comp, 4);
    if (!data) {
        error = path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "cannot read PNG");
        return std::nullopt;
    }
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + static_cast<size_t>(w) * h * 4);
    stbi_image_free(data);
    return img;
}

}  // namespace furlab
