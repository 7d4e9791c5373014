// gpu_mesh.cpp: mesh upload and per-frame front-facing selection (see header).
#include "renderer/gpu_mesh.hpp"

#include <glm/geometric.hpp>

#include <cstddef>

namespace furlab {

GpuMesh::GpuMesh(const Mesh& mesh) : mesh_(mesh) {
    for (size_t t = 0; t < mesh_.triangle_count(); ++t) {
        const glm::vec3& a = mesh_.vertices[mesh_.indices[3 * t]].position;
        const glm::vec3& b = mesh_.vertices[mesh_.indices[3 * t + 1]].position;
        const glm::vec3& c = mesh_.vertices[mesh_.indices[3 * t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a);
        float len = glm::length(n);
        face_normal_.push_back(len > 0 ? n / len : glm::vec3(0));
        face_center_.push_back((a + b + c) / 3.0f);
    }
    vao_ = gl::make_vertex_array();
    vbo_ = gl::make_buffer();
    ebo_full_ = gl::make_buffer();
    ebo_front_ = gl::make_buffer();
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.vertices.size() * sizeof(Vertex)),
                 mesh_.vertices.data(), GL_STATIC_DRAW);
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, tangent)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, uv)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_front_.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.indices.size() * sizeof(uint32_t)),
                 nullptr, GL_STREAM_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_full_.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.indices.size() * sizeof(uint32_t)),
                 mesh_.indices.data(), GL_STATIC_DRAW);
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
    scratch_.clear();
    for (size_t t = 0; t < face_normal_.size(); ++t) {
        glm::vec3 to_eye = eye_model - face_center_[t];
        float d = glm::dot(face_normal_[t], to_eye);
        // cos(angle) > -margin, without a square root: d > -margin * |to_eye|.
        if (d > 0.0f || d * d < margin * margin * glm::dot(to_eye, to_eye))
            scratch_.insert(scratch_.end(), &mesh_.indices[3 * t], &mesh_.indices[3 * t] + 3);
    }
    // A fresh store each frame (orphaning) so the driver never waits for the
    // previous frame's draws to finish reading the old one.
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(uint32_t)),
                 scratch_.data(), GL_STREAM_DRAW);
    return static_cast<GLsizei>(scratch_.size());
}

}  // namespace furlab
