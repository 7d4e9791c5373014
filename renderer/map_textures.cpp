// map_textures.cpp: the maps' textures (see header): the file stamps, the upload
// with the luminance in alpha, the white stand-in.
#include "renderer/map_textures.hpp"

#include "io/file_read.hpp"
#include "renderer/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdint>
#include <system_error>

namespace furlab {

GLint map_texture_unit(const FieldInfo& field) {
    GLint unit = kFirstMapUnit;
    for (const FieldInfo& f : fields()) {
        if (f.type != FieldType::Path) continue;
        if (f.key == field.key) return unit;
        ++unit;
    }
    return kFirstMapUnit;  // not a map: never asked
}

MapTextures::Stamp MapTextures::stamp_of(const std::string& path) {
    std::error_code ec;
    Stamp s;
    s.time = std::filesystem::last_write_time(path, ec);
    if (ec) return {};
    s.size = std::filesystem::file_size(path, ec);
    s.exists = !ec;
    return s;
}

bool MapTextures::upload(Entry& e, const std::string& name, std::string_view bytes, bool from_file) {
    GLint gl_max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &gl_max);
    // The header is judged against this GL's limit too, before anything is decoded.
    if (gl_max > 0) set_max_image_side(gl_max);
    std::optional<Image> img = from_file ? read_image(name, e.error) : decode_image(bytes, name, e.error);
    if (!img) return false;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (img->width > max_size || img->height > max_size) {
        e.error = name + ": " + std::to_string(img->width) + "x" + std::to_string(img->height) +
                  " is larger than this GL's textures (at most " + std::to_string(max_size) + " a side)";
        return false;
    }
    // Bottom row first: t = 0 is the image's bottom for GL and for assimp's UVs.
    flip_rows(*img);
    // Luminance (Rec. 709) in alpha: grey maps read it whatever their colour; white
    // gives 255, exactly 1 in the shader, so a white map equals none.
    for (size_t i = 0; i < img->rgba.size(); i += 4) {
        const double y = 0.2126 * img->rgba[i] + 0.7152 * img->rgba[i + 1] + 0.0722 * img->rgba[i + 2];
        img->rgba[i + 3] = static_cast<uint8_t>(std::lround(std::min(255.0, y)));
    }
    if (!e.texture) e.texture = gl::make_texture();
    glBindTexture(GL_TEXTURE_2D, e.texture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img->width, img->height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img->rgba.data());
    // Mipmaps: a map seen small (the whole model in a thumbnail) must not alias.
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // Repeat: the teapot's s runs on past 1 where it goes round.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    e.error.clear();
    return true;
}

GLuint MapTextures::texture(const std::string& path, std::string& error) {
    auto it = entries_.find(path);
    if (it != entries_.end() && it->second.embedded) {
        // Decoded once (add_embedded); bytes that did not decode say why each time.
        error = it->second.error;
        return it->second.texture.get();
    }
    const Stamp now = stamp_of(path);
    if (it != entries_.end() && it->second.stamp == now) {
        error = it->second.error;
        return it->second.error.empty() ? it->second.texture.get() : 0;
    }
    Entry& e = entries_[path];
    e.stamp = now;
    // A file that no longer reads keeps no stale picture: the map is off until fixed.
    if (!upload(e, path, {}, true)) {
        e.texture.reset();
        error = e.error;
        return 0;
    }
    return e.texture.get();
}

void MapTextures::add_embedded(const std::string& key, std::string_view bytes) {
    Entry& e = entries_[key];
    e.embedded = true;
    if (!upload(e, key, bytes, false)) e.texture.reset();
}

GLuint MapTextures::white() {
    if (!white_) {
        white_ = gl::make_texture();
        const uint8_t texel[4] = {255, 255, 255, 255};
        glBindTexture(GL_TEXTURE_2D, white_.get());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    return white_.get();
}

bool MapTextures::changed(const std::vector<std::string>& paths) const {
    for (const std::string& p : paths) {
        auto it = entries_.find(p);
        if (it == entries_.end()) return true;  // never loaded: the next draw loads it
        if (!it->second.embedded && !(it->second.stamp == stamp_of(p))) return true;
    }
    return false;
}

}  // namespace furlab
