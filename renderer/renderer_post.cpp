// renderer_post.cpp: the fourth pass of a frame: the scene, drawn offscreen with its
// coverage in alpha, filtered into the target by a separable Gaussian (blur.frag),
// over the whole frame or along the contour only (the contour filter of
// `antialias`), and in linear lighting graded to sRGB over the background
// (grade.glsl), scissored to the rectangle the model can cover (the whole frame when
// the environment is the backdrop). Also owns the two offscreen targets, made before
// the scene is drawn so a failure is known up front.
#include "renderer/renderer_parts.hpp"

#include "params/color_space.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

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
    // The intermediate keeps linear light as the scene does; otherwise 8 bits.
    const ColorDepth half_depth = depth == ColorDepth::half_float ? depth : ColorDepth::bits8;
    if (half_blurred_.width() != w || half_blurred_.height() != h || half_blurred_.color_depth() != half_depth) {
        if (!half_blurred_.create(w, h, error, half_depth)) {
            half_blurred_ = RenderTarget();
            return false;
        }
    }
    return true;
}

void Renderer::post_process(const Look& params, const RenderTarget& scene, const RenderTarget& out,
                            const PixelRect& model_drawn, const glm::mat4& view_proj) {
    const bool full = params.view.blur == Blur::full;
    const float sigma = params.view.blur == Blur::none ? kContourSigma : params.view.blur_radius;
    // Linear light without blur or contour filter: only the grade runs.
    const bool filter = params.view.blur != Blur::none || params.view.antialias;
    const bool linear = params.view.lighting_space == LightingSpace::linear;
    // The environment behind the model: light, so exposed and curved as the fur is, and
    // every pixel of the frame is graded.
    int backdrop = 0;
    if (params.scene.backdrop != Backdrop::color) {
        const std::string asked = format_value(*find_field("backdrop"), params);
        if (!linear) notes_.push_back("backdrop=" + asked + " needs lighting_space=linear; showing the background colour");
        else if (params.scene.environment == Environment::none)
            notes_.push_back("backdrop=" + asked + " without an environment; showing the background colour");
        else backdrop = params.scene.backdrop == Backdrop::environment ? 1 : 2;
    }
    const PixelRect model_rect = backdrop ? PixelRect{0, 0, out.width(), out.height()} : model_drawn;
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
    const ShaderProgram& blur = fixed_[index_of(backdrop ? ProgramId::blur_backdrop : ProgramId::blur)];
    glUseProgram(blur.id());
    glUniform1f(blur.uniform("u_blur_radius"), sigma);
    glUniform1i(blur.uniform("u_edges_only"), full ? 0 : 1);
    glUniform1i(blur.uniform("u_source"), 0);
    glUniform1i(blur.uniform("u_sharp"), 2);
    glUniform1i(blur.uniform("u_filter"), filter ? 1 : 0);
    // The grade (shaders/grade.glsl): the fur's linear light, exposed, tone mapped and
    // encoded, over the background as the panel shows it.
    glUniform1i(blur.uniform("u_grade"), linear ? 1 : 0);
    glUniform1f(blur.uniform("u_exposure_scale"), std::exp2(params.view.exposure));
    glUniform1i(blur.uniform("u_tone_curve"), params.view.tonemap == Tonemap::filmic ? 1 : 0);
    const glm::vec3 background = srgb_to_linear(params.scene.background);
    glUniform3f(blur.uniform("u_background_light"), background.r, background.g, background.b);
    glUniform1i(blur.uniform("u_backdrop_mode"), backdrop);
    if (backdrop) {
        const glm::mat4 inv = glm::inverse(view_proj);
        glUniformMatrix4fv(blur.uniform("u_inv_view_proj"), 1, GL_FALSE, glm::value_ptr(inv));
        glUniform1i(blur.uniform("u_backdrop_map"), kEnvironmentUnit);
        glUniform1f(blur.uniform("u_backdrop_rotation"), params.scene.environment_rotation);
        glUniform1f(blur.uniform("u_backdrop_intensity"), params.scene.environment_intensity);
        // Blurred: the mip level of 1/16 of the panorama's width (about 22 degrees).
        glUniform1f(blur.uniform("u_backdrop_lod"), backdrop == 2 ? 4.0f : 0.0f);
    }
    glBindVertexArray(empty_vao_.get());
    // Horizontal pass into the intermediate target.
    glActiveTexture(GL_TEXTURE0);
    if (filter) {
        half_blurred_.bind();
        glScissor(first_rect.x, first_rect.y, first_rect.width, first_rect.height);
        glBindTexture(GL_TEXTURE_2D, scene.color_texture());
        glUniform2f(blur.uniform("u_direction"), 1.0f / static_cast<float>(out.width()), 0.0f);
        glUniform1i(blur.uniform("u_final"), 0);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    // Vertical pass, mixed with the sharp frame by the mask, into the output.
    out.bind();
    glScissor(final_rect.x, final_rect.y, final_rect.width, final_rect.height);
    glBindTexture(GL_TEXTURE_2D, filter ? half_blurred_.color_texture() : scene.color_texture());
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
