// renderer_parts.hpp: what the files of the Renderer share and nobody else needs:
// the model a frame draws (its GPU mesh, silhouette edges and fin buffer, and the
// box and ball the post passes scissor to) and the constants of the passes. The
// Renderer's code is split by pass: renderer.cpp (create, the frame),
// renderer_programs.cpp (program variants and reload), renderer_noise.cpp (noise
// texture), renderer_maps.cpp (the maps' files and units), renderer_silhouettes.cpp (fins, background polygon), renderer_post.cpp
// (blur and contour filter), renderer_march.cpp (the marched method's pass). Internal to renderer/: not part of its interface.
#pragma once

#include "renderer/renderer.hpp"
#include "params/coats.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace furlab {

// Triangles this far (cosine) past edge-on are still submitted for the shells: the
// shell offset can turn a silhouette triangle towards the camera.
inline constexpr float kFrontMargin = 0.3f;
// The contour filter of `antialias` when no blur is asked for: a Gaussian of this
// sigma along the contour only (the shells' polygon edges alias there).
inline constexpr float kContourSigma = 0.7f;
// The environment's panorama (environment.glsl's u_env_map): past the maps' units.
inline constexpr GLint kEnvironmentUnit = 12;
// The key light's shadow map (displace.glsl's u_shadow_map), and its side in texels.
inline constexpr GLint kShadowUnit = 13;
inline constexpr int kShadowMapSize = 1024;
// The fur's opacity map (shadow.glsl's u_opacity_front and u_opacity_map), and its
// side: the fur's shadow is soft, and each of its shells is a pass over the map.
inline constexpr GLint kOpacityFrontUnit = 14;
inline constexpr GLint kOpacityUnit = 15;
inline constexpr int kOpacityMapSize = 128;
// The skinning pass's joint matrices (skin.vert's u_joint_matrices): past every unit
// the fur's programs use, so posing disturbs none of their bindings.
inline constexpr GLint kJointUnit = 16;

// Binds `fbo` and starts a depth-only pass into it, cleared to far, nearest kept, no
// blending or colour (the shadow map's and the opacity map's front).
inline void begin_depth_pass(GLuint fbo) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
}

// A row of the program table built from `dir` with `defines`, its blocks checked and
// bound, its samplers set (renderer_programs.cpp); empty with diagnostics on failure.
ShaderProgram build_program(const ProgramInfo& info, const std::filesystem::path& dir, const std::string& defines,
                            std::vector<ShaderDiagnostic>& diagnostics);

struct Renderer::Model {
    explicit Model(const Mesh& mesh)
        : Model(std::make_shared<const Mesh>(mesh), SilhouetteEdges::adjacency(mesh)) {}
    // A model the asset cache holds, prepared there: only the GL part is left.
    Model(std::shared_ptr<const Mesh> mesh, SilhouetteEdges::Adjacency&& adjacency)
        : gpu(std::move(mesh)), edges(gpu.mesh(), std::move(adjacency)) {
        const Mesh& m = gpu.mesh();
        vao = gl::make_vertex_array();
        vbo = gl::make_buffer();
        glBindVertexArray(vao.get());
        glBindBuffer(GL_ARRAY_BUFFER, vbo.get());
        const auto stride = static_cast<GLsizei>(sizeof(FinVertex));
        auto attr = [&](GLuint loc, GLint n, size_t offset) {
            glEnableVertexAttribArray(loc);
            glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset));
        };
        attr(0, 3, offsetof(FinVertex, vertex) + offsetof(Vertex, position));
        attr(1, 3, offsetof(FinVertex, vertex) + offsetof(Vertex, normal));
        attr(2, 4, offsetof(FinVertex, vertex) + offsetof(Vertex, tangent));
        attr(3, 2, offsetof(FinVertex, vertex) + offsetof(Vertex, uv));
        attr(4, 1, offsetof(FinVertex, height));
        attr(7, 3, offsetof(FinVertex, lag));
        glBindVertexArray(0);
        box = m.bounds();
        for (const Vertex& v : m.vertices) radius = std::max(radius, glm::length(v.position - box.center()));
        // A model that moves stays in the unit ball over its clips (skeleton_import.cpp).
        if (!m.skeleton.empty()) {
            box = {glm::vec3(-1.0f), glm::vec3(1.0f)};
            radius = 1.0f;
        }
    }
    GpuMesh gpu;
    SilhouetteEdges edges;
    gl::VertexArray vao;  // fins
    gl::Buffer vbo;
    std::vector<FinVertex> fins;
    // The mesh's box and a ball round it, for the post passes' scissor.
    Bounds box;
    float radius = 0.0f;  // of the ball round the box's centre
    // A skinned model's pose (renderer_skin.cpp): the joints' matrices, the posed
    // vertices read back for the fins and the front faces, and which pose they are.
    gl::Texture joint_matrices;
    gl::Framebuffer skin_fbo;  // the pass's 1x1 framebuffer (renderer_skin.cpp says why)
    gl::Renderbuffer skin_pixel;
    std::vector<Vertex> posed;
    std::vector<glm::vec3> posed_lag;  // each root's drag
    int posed_clip = -1;
    double posed_time = 0.0, posed_behind = 0.0;
    // Tells this model from one made later at the same address (the shadow map's key).
    const int serial = next_serial();
    static int next_serial() {
        static int count = 0;
        return ++count;
    }
};

}  // namespace furlab
