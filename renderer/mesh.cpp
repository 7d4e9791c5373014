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

glm::vec3 orthogonal_tangent(glm::vec3 n, glm::vec3 t) {
    glm::vec3 o = t - n * glm::dot(n, t);
    float len = glm::length(o);
    if (len > 1e-6f && std::isfinite(len)) return o / len;
    // Parallel (or zero) input: any perpendicular will do.
    glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(n, glm::cross(axis, n)));
}

}  // namespace furlab
