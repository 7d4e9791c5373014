// front_faces.cpp: front-facing triangle selection (see header).
#include "renderer/front_faces.hpp"

#include <glm/geometric.hpp>

namespace furlab {

FrontFaces::FrontFaces(const Mesh& mesh) : indices_(mesh.indices) {
    normal_.reserve(mesh.triangle_count());
    center_.reserve(mesh.triangle_count());
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const glm::vec3& a = mesh.vertices[mesh.indices[3 * t]].position;
        const glm::vec3& b = mesh.vertices[mesh.indices[3 * t + 1]].position;
        const glm::vec3& c = mesh.vertices[mesh.indices[3 * t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a);
        float len = glm::length(n);
        normal_.push_back(len > 0 ? n / len : glm::vec3(0));
        center_.push_back((a + b + c) / 3.0f);
    }
}

void FrontFaces::select(const glm::vec3& eye, float margin, std::vector<uint32_t>& out) const {
    out.clear();
    const float margin2 = margin * margin;
    for (size_t t = 0; t < normal_.size(); ++t) {
        glm::vec3 to_eye = eye - center_[t];
        float d = glm::dot(normal_[t], to_eye);
        // cos(angle) > -margin without a square root: d > 0, or d^2 < margin^2 |to_eye|^2.
        if (d > 0.0f || d * d < margin2 * glm::dot(to_eye, to_eye))
            out.insert(out.end(), &indices_[3 * t], &indices_[3 * t] + 3);
    }
}

}  // namespace furlab
