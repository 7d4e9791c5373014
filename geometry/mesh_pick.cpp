// mesh_pick.cpp: a ray against a mesh's triangles (see header).
#include "geometry/mesh_pick.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace furlab {

std::optional<MeshHit> pick_mesh(const Mesh& mesh, glm::vec3 origin, glm::vec3 direction) {
    std::optional<MeshHit> best;
    const size_t n = mesh.indices.size() / 3;
    for (size_t t = 0; t < n; ++t) {
        const glm::vec3 a = mesh.vertices[mesh.indices[3 * t]].position;
        const glm::vec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
        const glm::vec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
        const glm::vec3 e1 = b - a, e2 = c - a;
        const glm::vec3 p = glm::cross(direction, e2);
        const float det = glm::dot(e1, p);
        if (std::abs(det) < 1e-12f) continue;  // parallel, or a degenerate triangle
        const float inv = 1.0f / det;
        const glm::vec3 s = origin - a;
        const float u = glm::dot(s, p) * inv;
        if (u < 0.0f || u > 1.0f) continue;
        const glm::vec3 q = glm::cross(s, e1);
        const float v = glm::dot(direction, q) * inv;
        if (v < 0.0f || u + v > 1.0f) continue;
        const float d = glm::dot(e2, q) * inv;
        if (d <= 0.0f || (best && d >= best->distance)) continue;
        glm::vec3 nrm = glm::normalize(glm::cross(e1, e2));
        if (glm::dot(nrm, direction) > 0.0f) nrm = -nrm;
        best = MeshHit{origin + direction * d, nrm, d, static_cast<uint32_t>(t)};
    }
    return best;
}

}  // namespace furlab
