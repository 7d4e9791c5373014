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

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace furlab {
namespace {

void append_bytes(void* ctx, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(ctx);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

std::string sys_error(const std::string& path, const char* what) {
    return path + ": " + what + " (" + std::strerror(errno) + ")";
}

}  // namespace

bool write_png(const std::string& path, const Image& img, std::string& error) {
    std::vector<uint8_t> bytes;
    if (img.width < 1 || img.height < 1 ||
        !stbi_write_png_to_func(append_bytes, &bytes, img.width, img.height, 4, img.rgba.data(), img.width * 4)) {
        error = path + ": PNG encoding failed";
        return false;
    }
    std::string tmp = path + ".tmp-XXXXXX";
    int fd = mkstemp(tmp.data());
    if (fd < 0) {
        error = sys_error(path, "cannot create a temporary file beside it");
        return false;
    }
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error = sys_error(path, "write failed");
            ::close(fd);
            ::unlink(tmp.c_str());
            return false;
        }
        done += static_cast<size_t>(n);
    }
    // mkstemp makes the file 0600; an image is for sharing.
    fchmod(fd, 0644);
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        error = sys_error(path, "sync failed");
        ::unlink(tmp.c_str());
        return false;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        error = sys_error(path, "rename failed");
        ::unlink(tmp.c_str());
        return false;
    }
    return true;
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
