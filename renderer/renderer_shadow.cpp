// renderer_shadow.cpp: the key light's frame (an orthographic view that frames the
// model, its fur and, with the ground, the ground's shadow), shared by the shadow map
// and the opacity map (renderer_opacity.cpp); and the shadow map (Scene's shadows):
// the model's base surface drawn into a depth texture from the key light, before the
// frame is drawn. The fur and skin then compare their depth from the light with it
// (shaders/shadow.glsl) and take the key's direct light only where nothing of the
// model is nearer the light. The fur's shadow is the opacity map's.
// Not here: which lights are shadowed (lighting.glsl: the key alone).
#include "renderer/renderer_parts.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace furlab {

void Renderer::frame_key_light(Model& model, const Look& params, const glm::mat4& model_matrix) {
    // The light looks at the model's middle from outside its reach, along light_dir.
    const glm::vec3 l = glm::normalize(params.scene.light_dir);
    const glm::vec3 centre = glm::vec3(model_matrix * glm::vec4(model.box.center(), 1.0f));
    const float r = model.radius + fur_reach(params);
    const glm::vec3 from = centre + l * (2.0f * r);
    const glm::vec3 up = std::abs(l.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    // The model's shadow on the ground lies behind the model as the light sees it (the
    // same texels), but further away: up to its height over the ground over the
    // light's height above the horizon, which a low light makes long (cut at 8 r).
    float far = 3.5f * r;
    if (params.scene.ground) far += std::min(2.0f * r / std::max(l.y, 0.25f), 8.0f * r);
    light_.view_proj = glm::ortho(-r, r, -r, r, 0.5f * r, far) * glm::lookAt(from, centre, up);
    light_.from = from;
    light_.depth_per_unit = 1.0f / (far - 0.5f * r);
    // Clip space to the map's 0..1 texture and depth.
    const glm::mat4 to_texture = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    shadow_matrix_ = to_texture * light_.view_proj;
}

bool Renderer::draw_shadow_map(Model& model, const Look& params, const glm::mat4& model_matrix, double time) {
    if (!shadow_map_) {
        shadow_map_ = gl::make_texture();
        glActiveTexture(GL_TEXTURE0 + kShadowUnit);
        glBindTexture(GL_TEXTURE_2D, shadow_map_.get());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize, 0, GL_DEPTH_COMPONENT,
                     GL_UNSIGNED_INT, nullptr);
        // Compared by the sampler, bilinearly (2x2 percentage-closer filtering); past
        // the map's edge everything is lit.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        const float far_away[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, far_away);
        shadow_fbo_ = gl::make_framebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_map_.get(), 0);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            shadow_map_.reset();
            shadow_fbo_.reset();
            shadow_drawn_.reset();
            glActiveTexture(GL_TEXTURE0);
            notes_.push_back("shadows: cannot make the shadow map's framebuffer; drawing without shadows");
            return false;
        }
    }
    std::vector<ShaderDiagnostic> diags;
    const ProgramSet* progs = programs_for(params, diags);
    if (!progs) return false;

    const ShaderProgram& shell = program(*progs, ProgramId::shell);
    const ShadowDrawn drawn{light_.view_proj, model_matrix, model.serial, model.posed_clip,
                            model.posed_time, shell.id()};
    if (shadow_drawn_ != drawn) {
        shadow_drawn_ = drawn;
        // Not bound while drawn into (a feedback loop): FURLAB_SHADOWS programs sample it.
        glActiveTexture(GL_TEXTURE0 + kShadowUnit);
        glBindTexture(GL_TEXTURE_2D, 0);
        glActiveTexture(GL_TEXTURE0);
        upload_frame_block(shell, params, light_.view_proj, light_.from, model_matrix);
        add_coat_block(shell, params);
        blocks_.upload_coats();
        use(shell, 0, params, time);
        glUniform1i(shell.uniform("u_pass"), 0);
        glUniform1i(shell.uniform("u_first_layer"), 0);
        glViewport(0, 0, kShadowMapSize, kShadowMapSize);
        glDisable(GL_SCISSOR_TEST);
        begin_depth_pass(shadow_fbo_.get());
        glDisable(GL_CULL_FACE);  // open meshes (the teapot's lid) cast from both sides
        // Pushed away by its slope, so the skin does not shadow itself (acne).
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(2.0f, 4.0f);
        model.gpu.bind_full();
        glDrawElements(GL_TRIANGLES, model.gpu.full_index_count(), GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, shadow_map_.get());
    glActiveTexture(GL_TEXTURE0);
    return true;
}

}  // namespace furlab
