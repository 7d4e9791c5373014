// renderer.cpp: the shell passes (see header).
#include "renderer/renderer.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <string>

namespace furlab {
namespace {

// Triangles this far (cosine) past edge-on are still submitted for the shells: the
// shell offset can turn a silhouette triangle towards the camera.
constexpr float kFrontMargin = 0.3f;

}  // namespace

std::unique_ptr<Renderer> Renderer::create(const std::filesystem::path& shader_dir,
                                           std::vector<ShaderDiagnostic>& diagnostics) {
    std::unique_ptr<Renderer> r(new Renderer());
    r->shell_ = ShaderProgram::from_files(shader_dir / "shell.vert", shader_dir / "shell.frag", diagnostics);
    if (!r->shell_) return nullptr;
    return r;
}

GpuMesh& Renderer::mesh_for(const FurParams& params) {
    // Meshes are built on first use: a render of the sphere never pays for the teapot.
    if (params.model == static_cast<int>(Model::teapot)) {
        if (!teapot_) teapot_.emplace(make_teapot());
        return *teapot_;
    }
    if (!sphere_) sphere_.emplace(make_sphere());
    return *sphere_;
}

Camera Renderer::default_camera(const FurParams& params, float aspect) {
    const Mesh& m = mesh_for(params).mesh();
    std::vector<glm::vec3> tips;
    tips.reserve(m.vertices.size());
    for (const Vertex& v : m.vertices) tips.push_back(v.position + v.normal * params.length);
    return frame_points(tips, aspect);
}

void Renderer::upload_params(const ShaderProgram& prog, const FurParams& p) {
    for (const FieldInfo& f : fields()) {
        if (!f.shades) continue;
        GLint loc = prog.uniform("u_" + std::string(f.key));
        if (loc < 0) continue;  // declared but optimised out, or not used by this shader
        switch (f.type) {
        case FieldType::Int:
        case FieldType::Enum: glUniform1i(loc, p.*std::get<int FurParams::*>(f.member)); break;
        case FieldType::Float: glUniform1f(loc, p.*std::get<float FurParams::*>(f.member)); break;
        case FieldType::Bool: glUniform1i(loc, p.*std::get<bool FurParams::*>(f.member) ? 1 : 0); break;
        case FieldType::Color:
        case FieldType::Vec3: glUniform3fv(loc, 1, glm::value_ptr(p.*std::get<glm::vec3 FurParams::*>(f.member))); break;
        }
    }
}

void Renderer::draw_layers(GpuMesh& mesh, const FurParams& params, const glm::mat4& view_proj, const glm::vec3& eye,
                           int first_layer, int layer_count, bool blend) {
    glUseProgram(shell_.id());
    upload_params(shell_, params);
    glm::mat4 identity(1.0f);
    glUniformMatrix4fv(shell_.uniform("u_model_matrix"), 1, GL_FALSE, glm::value_ptr(identity));
    glUniformMatrix4fv(shell_.uniform("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniform3fv(shell_.uniform("u_eye_pos"), 1, glm::value_ptr(eye));
    glUniform1i(shell_.uniform("u_pass"), first_layer == 0 ? 0 : 1);
    glUniform1i(shell_.uniform("u_first_layer"), first_layer);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    if (blend) glEnable(GL_BLEND);
    else glDisable(GL_BLEND);
    mesh.bind_full();
    glDrawElementsInstanced(GL_TRIANGLES, mesh.full_index_count(), GL_UNSIGNED_INT, nullptr, layer_count);
    glBindVertexArray(0);
}

void Renderer::draw(const FurParams& params, const Camera& camera, double /*time*/, const RenderTarget& target,
                    const glm::mat4& model_matrix) {
    GpuMesh& mesh = mesh_for(params);
    target.bind();
    glClearColor(params.background.r, params.background.g, params.background.b, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const float aspect = static_cast<float>(target.width()) / static_cast<float>(target.height());
    const glm::mat4 view_proj = camera.projection(aspect) * camera.view();
    const glm::vec3 eye = camera.eye();

    glUseProgram(shell_.id());
    upload_params(shell_, params);
    glUniformMatrix4fv(shell_.uniform("u_model_matrix"), 1, GL_FALSE, glm::value_ptr(model_matrix));
    glUniformMatrix4fv(shell_.uniform("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniform3fv(shell_.uniform("u_eye_pos"), 1, glm::value_ptr(eye));
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);

    // 1. Base surface: opaque, writes the depth that rejects every shell fragment
    //    hidden behind the model before it is shaded.
    glDisable(GL_BLEND);
    glUniform1i(shell_.uniform("u_pass"), 0);
    glUniform1i(shell_.uniform("u_first_layer"), 0);
    mesh.bind_full();
    glDrawElements(GL_TRIANGLES, mesh.full_index_count(), GL_UNSIGNED_INT, nullptr);
    // Hand the base to the rasteriser now: on llvmpipe the shells' vertex and binning
    // work (one CPU thread) then overlaps the base's shading (the raster threads)
    // instead of waiting for the end of the frame; measured 14 -> 19 fps at 640x480.
    // On a GPU it only starts the work a little earlier.
    glFlush();

    // 2. Shells 1..N: one instanced draw of the front-facing triangles, inner shell
    //    first (GL keeps instance order, so blending composites outwards correctly).
    if (params.shells > 0) {
        glm::vec3 eye_model = glm::vec3(glm::inverse(model_matrix) * glm::vec4(eye, 1.0f));
        mesh.bind_front();
        GLsizei count = mesh.select_front(eye_model, kFrontMargin);
        glEnable(GL_BLEND);
        // Colour blends over; alpha accumulates coverage so the target stays opaque.
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        glUniform1i(shell_.uniform("u_pass"), 1);
        glUniform1i(shell_.uniform("u_first_layer"), 1);
        glDrawElementsInstanced(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr, params.shells);
        glDepthMask(GL_TRUE);
    }
    glBindVertexArray(0);
    glDisable(GL_BLEND);
}

}  // namespace furlab
