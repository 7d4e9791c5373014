// renderer.hpp: draws one frame of shell fur into a RenderTarget: the opaque base
// surface (writes depth), then the shells 1..N in one instanced draw (blended,
// depth-tested, no depth writes, back faces culled). Every shading field of the table
// is uploaded as u_<key> by a loop over the table, so a new parameter needs no code
// here. Knows GL only: no window, no UI, no JSON.
#pragma once

#include "renderer/camera.hpp"
#include "renderer/fur_params.hpp"
#include "renderer/gpu_mesh.hpp"
#include "renderer/render_target.hpp"
#include "renderer/shader_program.hpp"

#include <glm/mat4x4.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace furlab {

class Renderer {
public:
    // Loads shell.vert/shell.frag from `shader_dir`. nullptr on failure, with the
    // file:line diagnostics in `diagnostics`.
    static std::unique_ptr<Renderer> create(const std::filesystem::path& shader_dir,
                                            std::vector<ShaderDiagnostic>& diagnostics);

    // The camera that frames `model` with its fur at `aspect`.
    Camera default_camera(const FurParams& params, float aspect);

    // One frame. `model_matrix` turns the model (the editor's Shift-drag).
    void draw(const FurParams& params, const Camera& camera, double time, const RenderTarget& target,
              const glm::mat4& model_matrix = glm::mat4(1.0f));

    // Draws `layer_count` shells starting at `first_layer` of an arbitrary mesh with
    // the given matrices, blending off, into the bound framebuffer: what the GL tests
    // use to compare the shader's fur function with the CPU reference.
    void draw_layers(GpuMesh& mesh, const FurParams& params, const glm::mat4& view_proj, const glm::vec3& eye,
                     int first_layer, int layer_count, bool blend);

    GpuMesh& mesh_for(const FurParams& params);
    const ShaderProgram& shell_program() const { return shell_; }

private:
    Renderer() = default;
    void upload_params(const ShaderProgram& prog, const FurParams& params);

    ShaderProgram shell_;
    std::optional<GpuMesh> sphere_, teapot_;
};

}  // namespace furlab
