// renderer_maps.cpp: the Renderer's maps (density_map, length_map, color_map): which
// file each field draws with (the model's own colour texture standing in for an
// empty color_map) and binding them to their units for a frame. The files are the
// asset cache's, the textures map_textures.cpp's, the shaders' use maps.glsl's.
#include "renderer/renderer_parts.hpp"

namespace furlab {

std::optional<Look> Renderer::with_model_maps(const Look& params, Model& model) const {
    // (A texture inside the model file is the cache's to decode, under "FILE#*N".)
    const Mesh& mesh = model.gpu.mesh();
    if (!params.coats[0].color_map.empty() || mesh.color_texture.empty()) return std::nullopt;
    Look out = params;
    out.coats[0].color_map = mesh.color_texture;
    return out;
}

void Renderer::bind_maps(const Look& params) {
    bool any = false;
    for (const FieldInfo& f : fields())
        any |= f.type == FieldType::Path && f.shades && file_path_of(f, params) != nullptr;
    if (!any) return;  // FURLAB_MAPS 0: the shaders sample no map
    for (const FieldInfo& f : fields()) {
        if (f.type != FieldType::Path || !f.shades) continue;
        const std::string* path = file_path_of(f, params);
        std::string error;
        // A texture uploaded here binds itself (and then nothing) to the active unit:
        // unit 0, which no map reads, not the unit of the map bound just before.
        glActiveTexture(GL_TEXTURE0);
        const bool srgb = f.color_texels && params.view.lighting_space == LightingSpace::linear;
        GLuint tex = path ? maps_.texture(*path, *assets_, error, srgb) : 0;
        if (path && tex == 0) notes_.push_back(error + "; drawing without the " + std::string(f.key));
        if (!tex) tex = maps_.stand_in(f);
        glActiveTexture(GL_TEXTURE0 + map_texture_unit(f));
        glBindTexture(GL_TEXTURE_2D, tex);
    }
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace furlab
