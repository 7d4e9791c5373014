// map_textures.hpp: the artist's maps (the Path fields of the table: density_map,
// length_map, color_map) as GL textures: each image file read once (io/file_read,
// stb_image from memory) and read again whenever its modification time or size
// changes, so a map painted in another program and saved shows at the next frame.
// Uploaded as RGBA8 with the image's colour in rgb and its luminance in alpha (what
// the density and length maps read), rows bottom first (GL's and assimp's t = 0 is
// the image's bottom), mipmapped and repeating. A field with no map samples a white
// texel, so its factor is exactly 1. Which field binds to which unit is the table's
// order. Not here: which path a field names (the renderer, with the model's own
// colour texture when color_map is empty), nor the shaders' use (shaders/maps.glsl).
#pragma once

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
    // The texture of the image file `path`: loaded on first use, again when the file
    // changed on disk. 0 with `error` ("FILE: what is wrong") when it cannot be read;
    // tried again once the file changes.
    GLuint texture(const std::string& path, std::string& error);
    // Bytes of a texture that lives inside a model file (a glTF's "*0"), under `key`:
    // decoded now; texture(key) then returns it (it never changes on disk).
    void add_embedded(const std::string& key, std::string_view bytes);
    // A 1x1 white texture, for a field without a map.
    GLuint white();
    // Whether any of `paths` (loaded before) changed on disk since: a stat each, for
    // the editor's decision to draw again.
    bool changed(const std::vector<std::string>& paths) const;

private:
    struct Stamp {
        bool exists = false;
        std::filesystem::file_time_type time{};
        std::uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    struct Entry {
        gl::Texture texture;
        Stamp stamp;
        std::string error;
        bool embedded = false;
    };
    static Stamp stamp_of(const std::string& path);
    static bool upload(Entry& e, const std::string& name, std::string_view bytes, bool from_file);
    std::map<std::string, Entry> entries_;
    gl::Texture white_;
};

}  // namespace furlab
