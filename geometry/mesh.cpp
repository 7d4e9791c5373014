// mesh.cpp: what every Mesh shares (bounds, face frames, welding by position) and the
// tangent helper the generators use. Not here: building or importing meshes.
#include "geometry/mesh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>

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
    face_frames(mesh.indices, mesh.vertices, f);
    return f;
}

void face_frames(const std::vector<uint32_t>& indices, const std::vector<Vertex>& vertices, FaceFrames& f) {
    const size_t count = indices.size() / 3;
    f.normal.resize(count);
    f.center.resize(count);
    for (size_t t = 0; t < count; ++t) {
        const glm::vec3& a = vertices[indices[3 * t]].position;
        const glm::vec3& b = vertices[indices[3 * t + 1]].position;
        const glm::vec3& c = vertices[indices[3 * t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a);
        float len = glm::length(n);
        f.normal[t] = len > 0 ? n / len : glm::vec3(0);
        f.center[t] = (a + b + c) / 3.0f;
    }
}

namespace {

struct WeldKey {
    int64_t x, y, z;
    bool operator==(const WeldKey&) const = default;
};
struct WeldHash {
    size_t operator()(const WeldKey& k) const {
        return static_cast<size_t>(k.x * 73856093 ^ k.y * 19349663 ^ k.z * 83492791);
    }
};

// One loop for both overloads; `position(i)` reads the i-th of `n` positions.
template <class Position>
std::vector<uint32_t> weld(size_t n, Position position, float cells_per_unit) {
    auto coordinate = [cells_per_unit](float v) -> int64_t {
        // In float, as the silhouette edges always welded: a point within rounding of a
        // cell's edge falls on the same side as before, so the fins stay as they were.
        if (cells_per_unit > 0) return std::llround(v * cells_per_unit);
        return std::bit_cast<int32_t>(v + 0.0f);  // + 0: -0 becomes +0, equal as floats
    };
    std::unordered_map<WeldKey, uint32_t, WeldHash> first;
    first.reserve(n);
    std::vector<uint32_t> out(n);
    for (size_t i = 0; i < n; ++i) {
        const glm::vec3& p = position(i);
        const WeldKey key{coordinate(p.x), coordinate(p.y), coordinate(p.z)};
        out[i] = first.emplace(key, static_cast<uint32_t>(i)).first->second;
    }
    return out;
}

}  // namespace

std::vector<uint32_t> weld_positions(std::span<const glm::vec3> positions, float cells_per_unit) {
    return weld(positions.size(), [&](size_t i) -> const glm::vec3& { return positions[i]; }, cells_per_unit);
}

std::vector<uint32_t> weld_positions(const Mesh& mesh, float cells_per_unit) {
    return weld(mesh.vertices.size(), [&](size_t i) -> const glm::vec3& { return mesh.vertices[i].position; },
                cells_per_unit);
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
