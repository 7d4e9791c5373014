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

// A vertex as the skinning pass writes it: the posed vertex, and how far its root
// was behind a moment ago (the fur's drag, shaders' a_skin_lag, attribute 7).
struct PosedVertex {
    Vertex vertex;
    glm::vec3 lag;
};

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

    // A skinned mesh (Mesh::skin): the vertex array the skinning pass reads (the bind
    // pose and the skin, attributes 0-3, 5 and 6), and the buffer it writes, of
    // PosedVertex. show_pose() points every draw at that buffer (true: attributes 0-3
    // and the drag, 7) or at the bind pose again (false: no drag).
    bool skinned() const { return skin_vao_.get() != 0; }
    GLuint skin_input() const { return skin_vao_.get(); }
    GLuint posed_buffer() const { return posed_vbo_.get(); }
    void show_pose(bool posed);
    bool showing_pose() const { return showing_pose_; }
    // The front faces and the fins follow the pose's triangles (FrontFaces::pose).
    void pose_faces(const std::vector<Vertex>& vertices) { front_.pose(vertices); }
    void rest_faces() { front_.pose(mesh_->vertices); }

private:
    std::shared_ptr<const Mesh> mesh_;
    FrontFaces front_;
    std::vector<uint32_t> scratch_;
    gl::VertexArray vao_;
    gl::Buffer vbo_, ebo_full_, ebo_front_;
    gl::VertexArray skin_vao_;
    gl::Buffer skin_vbo_, posed_vbo_;
    bool showing_pose_ = false;
};

}  // namespace furlab
