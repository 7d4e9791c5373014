// renderer_post.cpp: the fourth pass of a frame: the scene, drawn offscreen with its
// coverage in alpha, filtered into the target by a separable Gaussian (blur.frag),
// over the whole frame or along the contour only (the contour filter of
// `antialias`), scissored to the rectangle the model can cover. Also owns the two
// offscreen targets, made before the scene is drawn so a failure is known up front.
#include "renderer/renderer_parts.hpp"

#include <cmath>

namespace furlab {

bool Renderer::prepare_post_targets(const RenderTarget& target, ColorDepth depth, std::string& error) {
    const int w = target.width(), h = target.height();
    if (scene_.width() != w || scene_.height() != h || scene_.color_depth() != depth) {
        if (!scene_.create(w, h, error, depth)) {
            scene_ = RenderTarget();  // sized 0: the next frame tries again
            return false;
        }
    }
    if (half_blurred_.width() != w || half_blurred_.height() != h) {
        if (!half_blurred_.create(w, h, error)) {
            half_blurred_ = RenderTarget();
            return false;
        }
    }
    return true;
}

void Renderer::post_process(const Look& params, const RenderTarget& scene, const RenderTarget& out,
                            const PixelRect& model_rect) {
    const bool full = params.view.blur == Blur::full;
    const float sigma = params.view.blur == Blur::none ? kContourSigma : params.view.blur_radius;
    // Outside the model's rectangle the scene is background, and so is its blur: a
    // clear writes it. The filter runs where its kernel (blur.frag's tap count, and a
    // pixel of bilinear reach) can see the model; the horizontal pass also covers
    // the rows the vertical pass reads.
    const int reach = static_cast<int>(std::ceil(2.5f * std::max(sigma, 0.3f))) + 1;
    const PixelRect final_rect = model_rect.grown(reach, reach, out.width(), out.height());
    const PixelRect first_rect = model_rect.grown(reach, 2 * reach, out.width(), out.height());
    out.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(params.scene.background.r, params.scene.background.g, params.scene.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (final_rect.empty()) return;
    glEnable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    const ShaderProgram& blur = fixed_[index_of(ProgramId::blur)];
    glUseProgram(blur.id());
    glUniform1f(blur.uniform("u_blur_radius"), sigma);
    glUniform1i(blur.uniform("u_edges_only"), full ? 0 : 1);
    glUniform1i(blur.uniform("u_source"), 0);
    glUniform1i(blur.uniform("u_sharp"), 2);
    glBindVertexArray(empty_vao_.get());
    // Horizontal pass into the intermediate target.
    half_blurred_.bind();
    glScissor(first_rect.x, first_rect.y, first_rect.width, first_rect.height);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, scene.color_texture());
    glUniform2f(blur.uniform("u_direction"), 1.0f / static_cast<float>(out.width()), 0.0f);
    glUniform1i(blur.uniform("u_final"), 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    // Vertical pass, mixed with the sharp frame by the mask, into the output.
    out.bind();
    glScissor(final_rect.x, final_rect.y, final_rect.width, final_rect.height);
    glBindTexture(GL_TEXTURE_2D, half_blurred_.color_texture());
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, scene.color_texture());
    glActiveTexture(GL_TEXTURE0);
    glUniform2f(blur.uniform("u_direction"), 0.0f, 1.0f / static_cast<float>(out.height()));
    glUniform1i(blur.uniform("u_final"), 1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
}

}  // namespace furlab
