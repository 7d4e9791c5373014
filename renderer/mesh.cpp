// mesh.cpp: what every Mesh shares (bounds) and the tangent helper the generators use.
#include "renderer/mesh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace furlab {

Bounds Mesh::bounds() const {
    Bounds b;
    if (vertices.empty()) return b;
    b.min = b.max = vertices.front().position;
    for (const Vertex& v : vertices) {
        b.min = glm::min(b.min, v.position);
        b.max = glm::max(b.max, v.position);
    }
    return b;
}

FaceFrames face_frames(const Mesh& mesh) {
    FaceFrames f;
    f.normal.reserve(mesh.triangle_count());
    f.center.reserve(mesh.triangle_count());
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const glm::vec3& a = mesh.vertices[mesh.indices[3 * t]].position;
        const glm::vec3& b = mesh.vertices[mesh.indices[3 * t + 1]].position;
        const glm::vec3& c = mesh.vertices[mesh.indices[3 * t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a);
        float len = glm::length(n);
        f.normal.push_back(len > 0 ? n / len : glm::vec3(0));
        f.center.push_back((a + b + c) / 3.0f);
    }
    return f;
}

glm::vec3 orthogonal_tangent(glm::vec3 n, glm::vec3 t) {
    glm::vec3 o = t - n * glm::dot(n, t);
    float len = glm::length(o);
    if (len > 1e-6f && std::isfinite(len)) return o / len;
    // Parallel (or zero) input: any perpendicular will do.
    glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(n, glm::cross(axis, n)));
}

}  // namespace furlab
