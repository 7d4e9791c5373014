// renderer_maps.cpp: the Renderer's maps (density_map, length_map, color_map): which
// file each field draws with (the model's own colour texture standing in for an
// empty color_map), loading them for the headless commands' checks, binding them to
// their units for a frame, and the editor's question whether one changed on disk.
// The textures themselves are map_textures.cpp's; the shaders' use maps.glsl's.
#include "renderer/renderer_parts.hpp"

namespace furlab {

std::optional<FurParams> Renderer::with_model_maps(const FurParams& params, Model& model) {
    const Mesh& mesh = model.gpu.mesh();
    if (!params.color_map.empty() || mesh.color_texture.empty()) return std::nullopt;
    // A texture inside the model file is decoded once, under its "FILE#*N" key.
    if (!mesh.color_texture_bytes.empty() && !model.embedded_loaded) {
        maps_.add_embedded(mesh.color_texture, mesh.color_texture_bytes);
        model.embedded_loaded = true;
    }
    FurParams out = params;
    out.color_map = mesh.color_texture;
    return out;
}

std::string Renderer::model_color_texture(const FurParams& params) {
    return model_for(params).gpu.mesh().color_texture;
}

bool Renderer::load_maps(const FurParams& params, std::string& error, std::string* failed_key) {
    for (const FieldInfo& f : fields()) {
        if (f.type != FieldType::Path || !f.shades) continue;
        const std::string* path = file_path_of(f, params);
        if (!path || maps_.texture(*path, error) != 0) continue;
        if (failed_key) *failed_key = std::string(f.key);
        return false;
    }
    return true;
}

void Renderer::bind_maps(const FurParams& params) {
    bool any = false;
    for (const FieldInfo& f : fields())
        any |= f.type == FieldType::Path && f.shades && file_path_of(f, params) != nullptr;
    if (!any) return;  // FURLAB_MAPS 0: the shaders sample no map
    for (const FieldInfo& f : fields()) {
        if (f.type != FieldType::Path || !f.shades) continue;
        const std::string* path = file_path_of(f, params);
        std::string error;
        GLuint tex = path ? maps_.texture(*path, error) : 0;
        if (path && tex == 0) notes_.push_back(error + "; drawing without the " + std::string(f.key));
        glActiveTexture(GL_TEXTURE0 + map_texture_unit(f));
        glBindTexture(GL_TEXTURE_2D, tex ? tex : maps_.white());
    }
    glActiveTexture(GL_TEXTURE0);
}

bool Renderer::maps_changed(const FurParams& asked) {
    const std::optional<FurParams> patched = with_model_maps(asked, model_for(asked));
    const FurParams& params = patched ? *patched : asked;
    // Every coat's maps: a coat's map saved again by a paint program redraws as well.
    std::vector<std::string> paths;
    for (int c = 0; c < coat_count(params); ++c)
        for (const FieldInfo& f : fields())
            if (const std::string* path = f.type == FieldType::Path ? file_path_of(f, coat_holder(params, c)) : nullptr)
                paths.push_back(*path);
    return maps_.changed(paths);
}

}  // namespace furlab
