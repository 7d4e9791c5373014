// renderer_march.cpp: the marched method's pass (method=march): the base pass's depth
// copied into a texture the marched fragments read, then the outermost shell drawn
// once with march.frag, which walks each pixel's ray through the layers. Not here:
// the base surface, fins and post, which both methods share (renderer.cpp).
#include "renderer/renderer_parts.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace furlab {

bool Renderer::copy_base_depth(const RenderTarget& scene) {
    const int w = scene.width(), h = scene.height();
    if (base_depth_w_ != w || base_depth_h_ != h) {
        base_depth_ = gl::make_texture();
        glBindTexture(GL_TEXTURE_2D, base_depth_.get());
        // The format of RenderTarget's depth buffer: a blit copies depth only between equal formats.
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, w, h, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        base_depth_fbo_ = gl::make_framebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, base_depth_fbo_.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, base_depth_.get(), 0);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
        base_depth_w_ = complete ? w : 0;
        base_depth_h_ = complete ? h : 0;
        if (!complete) {
            scene.bind();
            return false;
        }
    }
    // Read from the scene, drawn into the texture: a copy, so the marched pass can sample
    // the depth while the scene's own depth buffer still rejects its hidden fragments
    // (sampling an attachment of the bound framebuffer is undefined in GL 3.3).
    glBindFramebuffer(GL_READ_FRAMEBUFFER, scene.framebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, base_depth_fbo_.get());
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    scene.bind();
    return true;
}

bool Renderer::draw_march(Model& model, const ShaderProgram& march, const Look& params, const RenderTarget& scene,
                          const glm::mat4& view_proj, double time, const MarchSlab& slab) {
    if (slab.copy_depth && !copy_base_depth(scene)) {
        notes_.push_back("method=march: cannot make the depth texture it reads; drawing no fur");
        return false;
    }
    use(march, slab.coat_block, params, time);
    glUniform1i(march.uniform("u_march_top"), slab.top < 0 ? params.view.shells : slab.top);
    glUniform1i(march.uniform("u_march_bottom"), slab.bottom);
    glActiveTexture(GL_TEXTURE0 + kBaseDepthUnit);
    glBindTexture(GL_TEXTURE_2D, base_depth_.get());
    glActiveTexture(GL_TEXTURE0);
    const glm::mat4 inverse = glm::inverse(view_proj);
    glUniformMatrix4fv(march.uniform("u_inv_view_proj"), 1, GL_FALSE, glm::value_ptr(inverse));
    glUniform2f(march.uniform("u_target_size"), static_cast<float>(scene.width()), static_cast<float>(scene.height()));
    // The hull's front faces only, tested against the base's depth (a nearer part of
    // the model hides the coat behind it) without writing it: the fins that follow
    // test against the skin, as with the shells.
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    // march.frag composites its layers itself: its colour is premultiplied by its alpha.
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    model.gpu.bind_full();
    // With a stop check, the one pass goes in bands of rows (a scissor), each finished
    // before the check: the march has no shells to batch. Scissoring changes no
    // fragment, so the pixels are the same.
    const int band = stop_ ? kStopCheckRows : scene.height();
    if (stop_) glEnable(GL_SCISSOR_TEST);
    for (int y = 0; y < scene.height(); y += band) {
        if (stop_) glScissor(0, y, scene.width(), band);
        glDrawElements(GL_TRIANGLES, model.gpu.full_index_count(), GL_UNSIGNED_INT, nullptr);
        if (!stop_ || y + band >= scene.height()) continue;
        glFinish();
        if (stop_()) {
            interrupted_ = true;
            break;
        }
    }
    if (stop_) glDisable(GL_SCISSOR_TEST);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    return !interrupted_;
}

}  // namespace furlab
