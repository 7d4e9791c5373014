// renderer_opacity.cpp: the fur's deep opacity map (Scene's self_shadow; Yuksel and
// Keyser 2008), drawn from the key light before the frame, in the key light's frame
// (renderer_shadow.cpp). Two passes over every coat, with the opacity program (the
// shell program built with FURLAB_OPACITY_PASS, program_table.hpp):
// 1. the outermost shell of each coat drawn whole into a depth texture: where the fur
//    begins, seen from the light (the front);
// 2. every stride-th shell, each fragment's coverage as optical depth (-log of its
//    transmittance, times the stride), added into the four channels whose depth below
//    the front lies beyond it (the bounds, in the coat's reach).
// shaders/shadow.glsl then reads, at any point, the optical depth above it by
// interpolating the four sums at its depth below the front. The model's own shadow is
// the shadow map's (draw_shadow_map); this map holds the fur only.
// Not here: the lookup (shadow.glsl), and which lights are shadowed (the key alone).
#include "renderer/renderer_parts.hpp"

#include <cmath>

namespace furlab {
namespace {

// About this many shells are drawn, however many the coat has: the shadow is soft
// and changes slowly with height, and each shell costs a pass over the map.
constexpr int kOpacityShells = 8;

}  // namespace

bool Renderer::make_opacity_targets() {
    if (opacity_map_) return true;
    auto texture = [](gl::Texture& t, GLint unit, GLint internal, GLenum format, GLenum type, GLint filter) {
        t = gl::make_texture();
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, t.get());
        glTexImage2D(GL_TEXTURE_2D, 0, internal, kOpacityMapSize, kOpacityMapSize, 0, format, type, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    };
    // The front read as it is (no compare), by the nearest texel: averaging a fur
    // texel's depth with the cleared 1 of its bare neighbour made a front no fur has.
    texture(opacity_front_, kOpacityFrontUnit, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, GL_NEAREST);
    const float far_away[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, far_away);
    // The sums, blended in half floats (optical depths of tens), filtered bilinearly.
    texture(opacity_map_, kOpacityUnit, GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, GL_LINEAR);
    const float none[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, none);
    glActiveTexture(GL_TEXTURE0);
    opacity_front_fbo_ = gl::make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, opacity_front_fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, opacity_front_.get(), 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    opacity_fbo_ = gl::make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, opacity_fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, opacity_map_.get(), 0);
    ok = ok && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (!ok) {
        opacity_map_.reset();
        opacity_front_.reset();
        opacity_fbo_.reset();
        opacity_front_fbo_.reset();
        notes_.push_back("self_shadow: cannot make the opacity map's framebuffers; drawing without self-shadowing");
    }
    return ok;
}

glm::vec4 Renderer::opacity_bounds(const Look& params) const {
    // Depths below the front, in the map's depth units: a quarter, half and all of the
    // coat's reach (a light straight down the strands crosses the coat in one reach),
    // and twice it (a light across the coat, near the terminator). A point deeper
    // than that (on the far side, the light through the model) reads the last sum.
    const float reach = std::max(fur_reach(params), 1e-3f) * light_.depth_per_unit;
    return glm::vec4(0.25f, 0.5f, 1.0f, 2.0f) * reach;
}

void Renderer::clear_opacity_map() {
    glBindFramebuffer(GL_FRAMEBUFFER, opacity_front_fbo_.get());
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, opacity_fbo_.get());
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0 + kOpacityFrontUnit);
    glBindTexture(GL_TEXTURE_2D, opacity_front_.get());
    glActiveTexture(GL_TEXTURE0 + kOpacityUnit);
    glBindTexture(GL_TEXTURE_2D, opacity_map_.get());
    glActiveTexture(GL_TEXTURE0);
}

bool Renderer::draw_opacity_map(Model& model, const Look& params, const glm::mat4& model_matrix, double time) {
    if (!make_opacity_targets()) return false;
    // One coat, or each coat of several as its own look (its program and layers).
    std::vector<CoatPass> coats;
    const bool stacked = coat_count(params) > 1 || !params.coats[0].visible;
    if (stacked) {
        coats = coat_passes(params, model);
    } else {
        std::vector<ShaderDiagnostic> diags;
        const ProgramSet* progs = programs_for(params, diags);
        if (!progs) return false;
        coats.push_back({params, progs});
    }
    // The shell program's layout serves every coat's block (blocks_agree checks it).
    // No coat drawn (all hidden, or none built): the maps are cleared, nothing shadows
    // (the last frame's fur would otherwise still shadow the skin).
    const ShaderProgram* first = coats.empty() ? nullptr : &program(*coats.front().programs, ProgramId::opacity);
    if (!first || !*first) {
        clear_opacity_map();
        return false;
    }
    upload_frame_block(*first, params, light_.view_proj, light_.from, model_matrix);
    for (const CoatPass& c : coats) add_coat_block(program(*c.programs, ProgramId::opacity), c.params);
    blocks_.upload_coats();

    // Not bound while drawn into (a feedback loop).
    for (GLint unit : {kOpacityFrontUnit, kOpacityUnit}) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    glViewport(0, 0, kOpacityMapSize, kOpacityMapSize);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);  // the light sees the coat from any side
    model.gpu.bind_full();
    const GLsizei indices = model.gpu.full_index_count();

    // 1. The front: each coat's outermost shell, the nearest kept.
    begin_depth_pass(opacity_front_fbo_.get());
    for (size_t c = 0; c < coats.size(); ++c) {
        const ShaderProgram& prog = program(*coats[c].programs, ProgramId::opacity);
        use(prog, stacked ? 1 + c : 0, coats[c].params, time);
        bind_maps(coats[c].params);
        glUniform1i(prog.uniform("u_pass"), 2);
        glUniform1i(prog.uniform("u_first_layer"), coats[c].params.view.shells);
        glUniform1i(prog.uniform("u_layer_stride"), 1);
        glDrawElements(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    // 2. The sums: every stride-th shell (from the middle of the first stride), added.
    glActiveTexture(GL_TEXTURE0 + kOpacityFrontUnit);
    glBindTexture(GL_TEXTURE_2D, opacity_front_.get());
    glActiveTexture(GL_TEXTURE0);
    glBindFramebuffer(GL_FRAMEBUFFER, opacity_fbo_.get());
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (size_t c = 0; c < coats.size(); ++c) {
        const ShaderProgram& prog = program(*coats[c].programs, ProgramId::opacity);
        const int shells = std::max(coats[c].params.view.shells, 1);
        const int stride = std::max(1, (shells + kOpacityShells - 1) / kOpacityShells);
        const int first_layer = std::max(1, (stride + 1) / 2);
        const int count = (shells - first_layer) / stride + 1;
        use(prog, stacked ? 1 + c : 0, coats[c].params, time);
        bind_maps(coats[c].params);
        glUniform1i(prog.uniform("u_pass"), 1);
        glUniform1i(prog.uniform("u_first_layer"), first_layer);
        glUniform1i(prog.uniform("u_layer_stride"), stride);
        glDrawElementsInstanced(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr, count);
    }
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glActiveTexture(GL_TEXTURE0 + kOpacityUnit);
    glBindTexture(GL_TEXTURE_2D, opacity_map_.get());
    glActiveTexture(GL_TEXTURE0);
    return true;
}

}  // namespace furlab
