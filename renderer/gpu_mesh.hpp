// gpu_mesh.hpp: a Mesh uploaded to GL (one interleaved vertex buffer, its full index
// buffer) plus a second, per-frame index buffer holding only the triangles that can
// face the camera. On llvmpipe every triangle submitted costs setup time even when the
// GPU's back-face culling throws it away, and the shells submit the mesh N times, so
// choosing the front half once on the CPU halves the geometry work of every shell.
#pragma once

#include "geometry/front_faces.hpp"
#include "renderer/gl_handles.hpp"
#include "geometry/mesh.hpp"

#include <glm/mat4x4.hpp>

#include <memory>
#include <vector>

namespace furlab {

class GpuMesh {
public:
    explicit GpuMesh(const Mesh& mesh);
    explicit GpuMesh(Mesh&& mesh);  // taken, not copied (a big model's 100 MB)
    // Shared with its owner (the asset cache's model): one copy of a big mesh.
    explicit GpuMesh(std::shared_ptr<const Mesh> mesh);
    // Not movable: front_ refers to *mesh_.
    GpuMesh(GpuMesh&&) = delete;

    const Mesh& mesh() const { return *mesh_; }
    GLuint vertex_array() const { return vao_.get(); }
    GLsizei full_index_count() const { return static_cast<GLsizei>(mesh_->indices.size()); }

    // Fills the front index buffer with the triangles whose face normal is within
    // `margin` (a cosine) of facing `eye_model` (the eye in model space); the margin
    // keeps triangles that only turn towards the camera once offset into a shell.
    // Returns the index count. Call with the front buffer bound by bind_front().
    GLsizei select_front(const glm::vec3& eye_model, float margin);
    void bind_full() const;
    void bind_front() const;

private:
    std::shared_ptr<const Mesh> mesh_;
    FrontFaces front_;
    std::vector<uint32_t> scratch_;
    gl::VertexArray vao_;
    gl::Buffer vbo_, ebo_full_, ebo_front_;
};

}  // namespace furlab
