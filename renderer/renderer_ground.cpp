// renderer_ground.cpp: the shadow-catching ground (Scene's ground): a square on the
// horizontal plane through the lowest fur tip, under the model's middle, showing only
// the key light's shadow of the model and its fur (shaders/ground.frag), drawn after
// the base (which hides the ground behind the model) and before the fur (which is
// laid over it). Its darkness stands for the key's share of the light on a ground
// lit by the key and an ambient sky; it is no lit surface of its own.
// Not here: the maps it reads (renderer_shadow.cpp, renderer_opacity.cpp).
#include "renderer/renderer_parts.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <limits>

namespace furlab {
namespace {

// A full shadow's darkening of what is behind the ground.
constexpr float kGroundDarkness = 0.65f;

}  // namespace

void Renderer::draw_ground(Model& model, const Look& params, const glm::mat4& model_matrix, const glm::vec3& eye) {
    const ShaderProgram& ground = fixed_[index_of(ProgramId::ground)];
    if (!ground) return;
    // The lowest corner of the model's box as it stands, less the fur's reach: the
    // tips hanging under the model touch the ground.
    const Bounds& b = model.box;
    float lowest = std::numeric_limits<float>::max();
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
        lowest = std::min(lowest, (model_matrix * glm::vec4(corner, 1.0f)).y);
    }
    const float r = model.radius + fur_reach(params);
    const glm::vec3 middle = glm::vec3(model_matrix * glm::vec4(b.center(), 1.0f));
    const glm::vec3 centre(middle.x, lowest - fur_reach(params), middle.z);
    if (eye.y <= centre.y) return;  // seen from below, the plane would hide the model's shadow side
    glUseProgram(ground.id());
    glUniform3fv(ground.uniform("u_ground_center"), 1, glm::value_ptr(centre));
    glUniform1f(ground.uniform("u_ground_half"), 4.0f * r);
    glUniform1f(ground.uniform("u_ground_fade_from"), 1.5f * r);
    glUniform1f(ground.uniform("u_ground_fade_to"), 4.0f * r);
    glUniform1f(ground.uniform("u_ground_darkness"), kGroundDarkness);
    if (const GLint s = ground.uniform("u_shadow_map"); s >= 0) glUniform1i(s, kShadowUnit);
    if (const GLint s = ground.uniform("u_opacity_front"); s >= 0) glUniform1i(s, kOpacityFrontUnit);
    if (const GLint s = ground.uniform("u_opacity_map"); s >= 0) glUniform1i(s, kOpacityUnit);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(polygon_vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glBindVertexArray(0);
    glEnable(GL_CULL_FACE);
}

}  // namespace furlab
