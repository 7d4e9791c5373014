// map_textures.cpp: the maps' textures (see header): the upload of what the asset
// cache decoded, again when its id changes, and the white stand-in.
#include "renderer/map_textures.hpp"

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

GLuint MapTextures::texture(const std::string& path, const AssetCache& assets, std::string& error) {
    const MapImage* map = assets.map(path, error);
    if (!map) return 0;
    Entry& e = entries_[path];
    if (e.id == map->id) {
        error = e.error;
        return e.error.empty() ? e.texture.get() : 0;
    }
    e.id = map->id;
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
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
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

GLuint MapTextures::white() { return solid(white_, 255); }

GLuint MapTextures::stand_in(const FieldInfo& field) {
    // The comb's flow map leans by (texel - 128): its "none" is grey (shaders/comb.glsl).
    return field.key == "comb_map" ? solid(neutral_, 128) : white();
}

}  // namespace furlab
