// map_textures.hpp: the artist's maps (the Path fields of the table: density_map,
// length_map, color_map) as GL textures, uploaded from what the asset cache decoded
// (assets/asset_cache.hpp: rows bottom first, luminance in alpha) and uploaded again
// whenever the cache loaded a map anew (a map painted in another program and saved);
// a map painted in the editor takes only the texels its strokes changed.
// RGBA8 (or sRGB-decoded, for colours in linear lighting), mipmapped and repeating. A field with no map samples a white texel, so its
// factor is exactly 1 (the comb's flow map a grey one: no lean). Which field binds to which unit is the table's order. Not
// here: reading files (the cache's), which path a field names (the renderer, with the
// model's own colour texture when color_map is empty), nor the shaders' use
// (shaders/maps.glsl).
#pragma once

#include "assets/asset_cache.hpp"
#include "params/fur_params.hpp"
#include "renderer/gl_handles.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace furlab {

// Texture unit of the first map (0 is left alone, 1 is the noise).
inline constexpr GLint kFirstMapUnit = 2;
// The unit a Path field's sampler u_<key> reads: kFirstMapUnit + its index among the
// table's Path fields.
GLint map_texture_unit(const FieldInfo& field);

class MapTextures {
public:
    // The texture of the map `path` as `assets` holds it, uploaded on first use and
    // again when the cache loaded it anew. 0 with `error` ("FILE: what is wrong") when
    // the cache has no picture of it, or it is larger than this GL's textures.
    // `srgb`: the texels are sRGB colours the sampler decodes to linear light
    // (GL_SRGB8_ALPHA8; alpha, the luminance, stays as it is): a separate texture
    // from the same file's undecoded one.
    GLuint texture(const std::string& path, const AssetCache& assets, std::string& error, bool srgb = false);
    // A 1x1 white texture, for a field without a map.
    GLuint white();
    // What a field without a map reads: its none_texel (white, a factor of exactly 1;
    // the comb's flow map grey 128, no lean), one 1x1 texture for each value.
    GLuint stand_in(const FieldInfo& field);

private:
    struct Entry {
        gl::Texture texture;
        uint64_t id = 0;  // of the MapImage uploaded
        uint64_t revision = 0;  // of its changes taken
        std::string error;
        std::vector<Image> mips;  // levels 1.. as last uploaded by update(): a painted map's
    };
    // Takes a painted map's changes since `e` was uploaded: their texels, and the
    // mipmap texels above them averaged from the level below (kept in e.mips), so a
    // dab costs its own texels, not the whole map's upload. False when the changes
    // are no longer all logged: then the whole map is uploaded.
    bool update(Entry& e, const MapImage& map);
    std::map<std::string, Entry> entries_;
    std::map<uint8_t, gl::Texture> solids_;
    GLuint solid(gl::Texture& texture, uint8_t value);
};

}  // namespace furlab
