// gpu_mesh.cpp: mesh upload and per-frame front-facing selection (see header).
#include "renderer/gpu_mesh.hpp"

#include <cstddef>

namespace furlab {

GpuMesh::GpuMesh(const Mesh& mesh) : GpuMesh(Mesh(mesh)) {}

GpuMesh::GpuMesh(Mesh&& mesh) : GpuMesh(std::make_shared<const Mesh>(std::move(mesh))) {}

namespace {
// The mesh's vertex attributes 0-3 from the bound array buffer, laid out as Vertex
// (every `stride` bytes).
void vertex_attributes(GLsizei stride = static_cast<GLsizei>(sizeof(Vertex))) {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, tangent)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, uv)));
}
}  // namespace

GpuMesh::GpuMesh(std::shared_ptr<const Mesh> mesh) : mesh_(std::move(mesh)), front_(*mesh_) {
    vao_ = gl::make_vertex_array();
    vbo_ = gl::make_buffer();
    ebo_full_ = gl::make_buffer();
    ebo_front_ = gl::make_buffer();
    const auto vertex_bytes = static_cast<GLsizeiptr>(mesh_->vertices.size() * sizeof(Vertex));
    if (!mesh_->skin.empty()) {
        skin_vao_ = gl::make_vertex_array();
        skin_vbo_ = gl::make_buffer();
        posed_vbo_ = gl::make_buffer();
        glBindBuffer(GL_ARRAY_BUFFER, posed_vbo_.get());
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_->vertices.size() * sizeof(PosedVertex)), nullptr,
                     GL_DYNAMIC_COPY);
    }
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
    glBufferData(GL_ARRAY_BUFFER, vertex_bytes, mesh_->vertices.data(), GL_STATIC_DRAW);
    vertex_attributes();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_front_.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_->indices.size() * sizeof(uint32_t)),
                 nullptr, GL_STREAM_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_full_.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_->indices.size() * sizeof(uint32_t)),
                 mesh_->indices.data(), GL_STATIC_DRAW);
    if (skinned()) {
        glBindVertexArray(skin_vao_.get());
        vertex_attributes();  // the bind pose, from vbo_ (still bound)
        glBindBuffer(GL_ARRAY_BUFFER, skin_vbo_.get());
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_->skin.size() * sizeof(VertexSkin)),
                     mesh_->skin.data(), GL_STATIC_DRAW);
        const auto stride = static_cast<GLsizei>(sizeof(VertexSkin));
        glEnableVertexAttribArray(5);
        glVertexAttribIPointer(5, 4, GL_UNSIGNED_SHORT, stride, reinterpret_cast<void*>(offsetof(VertexSkin, joint)));
        glEnableVertexAttribArray(6);
        glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(VertexSkin, weight)));
    }
    glBindVertexArray(0);
}

void GpuMesh::show_pose(bool posed) {
    if (!skinned() || posed == showing_pose_) return;
    showing_pose_ = posed;
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, posed ? posed_vbo_.get() : vbo_.get());
    vertex_attributes(static_cast<GLsizei>(posed ? sizeof(PosedVertex) : sizeof(Vertex)));
    if (posed) {
        glEnableVertexAttribArray(7);
        glVertexAttribPointer(7, 3, GL_FLOAT, GL_FALSE, sizeof(PosedVertex),
                              reinterpret_cast<void*>(offsetof(PosedVertex, lag)));
    } else {
        glDisableVertexAttribArray(7);  // then GL's default value, 0: no drag
    }
    glBindVertexArray(0);
}

void GpuMesh::bind_full() const {
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_full_.get());
}

void GpuMesh::bind_front() const {
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_front_.get());
}

GLsizei GpuMesh::select_front(const glm::vec3& eye_model, float margin) {
    front_.select(eye_model, margin, scratch_);
    // A fresh store each frame (orphaning) so the driver never waits for the
    // previous frame's draws to finish reading the old one.
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(uint32_t)),
                 scratch_.data(), GL_STREAM_DRAW);
    return static_cast<GLsizei>(scratch_.size());
}

}  // namespace furlab
