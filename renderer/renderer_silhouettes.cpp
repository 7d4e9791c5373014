// renderer_silhouettes.cpp: the third pass of a frame, what covers the contour where
// the shells thin out: fins standing on the mesh's silhouette edges (found on the CPU
// each frame, silhouette_edges.cpp), or the seed's camera-facing background polygon
// (sphere only). The program is bound by the caller (renderer.cpp); this file sets
// the pass's own uniforms and geometry.
#include "renderer/renderer_parts.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace furlab {

void Renderer::draw_fins(Model& m, const glm::vec3& eye_model, bool build) {
    if (build) m.edges.build_fins(eye_model, m.fins);
    if (m.fins.empty()) return;
    glBindVertexArray(m.vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo.get());
    if (build)
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.fins.size() * sizeof(FinVertex)), m.fins.data(),
                     GL_STREAM_DRAW);
    // Fins are seen from both sides.
    glDisable(GL_CULL_FACE);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.fins.size()));
    glEnable(GL_CULL_FACE);
}

void Renderer::draw_background_polygon(const ShaderProgram& polygon, const Look& params, const Camera& camera,
                                       const glm::mat4& model_matrix) {
    const glm::mat4 view = camera.view();
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
    const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
    const glm::vec3 center = glm::vec3(model_matrix * glm::vec4(0, 0, 0, 1));
    // The unit sphere plus its fur; seen in perspective its contour lies a little
    // outside that radius in the centre plane.
    const float half = (1.0f + params.coats[0].length) * 1.1f;
    glUniform3fv(polygon.uniform("u_polygon_center"), 1, glm::value_ptr(center));
    glUniform3fv(polygon.uniform("u_polygon_right"), 1, glm::value_ptr(right * half));
    glUniform3fv(polygon.uniform("u_polygon_up"), 1, glm::value_ptr(up * half));
    glUniform1f(polygon.uniform("u_polygon_radius"), 1.0f);
    // The model's turn about the view axis and about the vertical: the fringe's sine
    // follows both, as the seed's two rotation variables did.
    glm::vec3 model_x = glm::vec3(model_matrix[0]);
    float phase = std::atan2(glm::dot(model_x, up), glm::dot(model_x, right)) + std::atan2(model_x.z, model_x.x);
    glUniform1f(polygon.uniform("u_polygon_phase"), phase);
    glm::vec3 view_light = glm::mat3(view) * glm::normalize(params.scene.light_dir);
    glUniform3fv(polygon.uniform("u_view_light"), 1, glm::value_ptr(view_light));
    glDisable(GL_CULL_FACE);
    glBindVertexArray(polygon_vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glEnable(GL_CULL_FACE);
}

}  // namespace furlab
