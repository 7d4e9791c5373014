// map_textures.cpp: the maps' textures (see header): the upload of what the asset
// cache decoded, again when its id changes, and the white stand-in.
#include "renderer/map_textures.hpp"

#include <algorithm>
#include <string>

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

GLuint MapTextures::texture(const std::string& path, const AssetCache& assets, std::string& error, bool srgb) {
    const MapImage* map = assets.map(path, error);
    if (!map) return 0;
    // (A NUL cannot be in a path, so the decoded texture's key is never a file's.)
    Entry& e = entries_[srgb ? path + std::string(1, '\0') + "srgb" : path];
    if (e.id == map->id && (e.revision == map->revision || !e.error.empty() || update(e, *map))) {
        error = e.error;
        return e.error.empty() ? e.texture.get() : 0;
    }
    e.id = map->id;
    e.revision = map->revision;
    e.mips.clear();
    const Image& img = map->image;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (img.width > max_size || img.height > max_size) {
        e.error = path + ": " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                  " is larger than this GL's textures (at most " + std::to_string(max_size) + " a side)";
        e.texture.reset();
        error = e.error;
        return 0;
    }
    e.error.clear();
    if (!e.texture) e.texture = gl::make_texture();
    glBindTexture(GL_TEXTURE_2D, e.texture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, img.width, img.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, img.rgba.data());
    // Mipmaps: a map seen small (the whole model in a thumbnail) must not alias.
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // Repeat: the teapot's s runs on past 1 where it goes round.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    return e.texture.get();
}

bool MapTextures::update(Entry& e, const MapImage& map) {
    const Image& base = map.image;
    if (map.changes.empty() || map.changes.front().revision > e.revision + 1) return false;
    MapImage::Change r{map.revision, base.width, base.height, -1, -1};
    for (const MapImage::Change& c : map.changes) {
        if (c.revision <= e.revision) continue;
        r.x0 = std::min(r.x0, std::max(c.x0, 0));
        r.y0 = std::min(r.y0, std::max(c.y0, 0));
        r.x1 = std::max(r.x1, std::min(c.x1, base.width - 1));
        r.y1 = std::max(r.y1, std::min(c.y1, base.height - 1));
    }
    e.revision = map.revision;
    if (r.x1 < r.x0 || r.y1 < r.y0) return true;
    glBindTexture(GL_TEXTURE_2D, e.texture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    auto upload = [](int level, const Image& img, int x0, int y0, int x1, int y1) {
        glPixelStorei(GL_UNPACK_ROW_LENGTH, img.width);
        glTexSubImage2D(GL_TEXTURE_2D, level, x0, y0, x1 - x0 + 1, y1 - y0 + 1, GL_RGBA, GL_UNSIGNED_BYTE,
                        img.at(x0, y0));
    };
    upload(0, base, r.x0, r.y0, r.x1, r.y1);
    // The levels above, each a 2x2 mean of the one below (as glGenerateMipmap's box),
    // made once for the whole map at the first change and then only where it changed.
    const bool fresh = e.mips.empty();
    for (int w = base.width, h = base.height; fresh && (w > 1 || h > 1);) {
        Image m;
        m.width = w = std::max(1, w / 2);
        m.height = h = std::max(1, h / 2);
        m.rgba.resize(static_cast<size_t>(m.width) * m.height * 4);
        e.mips.push_back(std::move(m));
    }
    const Image* below = &base;
    for (int level = 1; level <= static_cast<int>(e.mips.size()); ++level) {
        Image& m = e.mips[static_cast<size_t>(level - 1)];
        r.x0 = fresh ? 0 : std::min(r.x0 / 2, m.width - 1);
        r.y0 = fresh ? 0 : std::min(r.y0 / 2, m.height - 1);
        r.x1 = fresh ? m.width - 1 : std::min(r.x1 / 2, m.width - 1);
        r.y1 = fresh ? m.height - 1 : std::min(r.y1 / 2, m.height - 1);
        for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x) {
                const int xa = std::min(2 * x, below->width - 1), xb = std::min(2 * x + 1, below->width - 1);
                const int ya = std::min(2 * y, below->height - 1), yb = std::min(2 * y + 1, below->height - 1);
                uint8_t* t = m.at(x, y);
                for (int c = 0; c < 4; ++c)
                    t[c] = static_cast<uint8_t>((below->at(xa, ya)[c] + below->at(xb, ya)[c] + below->at(xa, yb)[c] +
                                                 below->at(xb, yb)[c] + 2) / 4);
            }
        upload(level, m, r.x0, r.y0, r.x1, r.y1);
        below = &m;
    }
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    return true;
}

GLuint MapTextures::solid(gl::Texture& texture, uint8_t value) {
    if (!texture) {
        texture = gl::make_texture();
        const uint8_t texel[4] = {value, value, value, 255};
        glBindTexture(GL_TEXTURE_2D, texture.get());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    return texture.get();
}

GLuint MapTextures::white() { return solid(solids_[255], 255); }

GLuint MapTextures::stand_in(const FieldInfo& field) { return solid(solids_[field.none_texel], field.none_texel); }

}  // namespace furlab
