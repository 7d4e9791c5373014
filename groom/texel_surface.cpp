// texel_surface.cpp: the texels' surface points (see header).
#include "groom/texel_surface.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace furlab {

uint64_t TexelSurface::cell_key(int cx, int cy, int cz) const {
    // 21 bits a coordinate, offset to be positive: ample for a model of radius 1.
    auto part = [](int c) { return static_cast<uint64_t>(c + (1 << 20)) & 0x1FFFFF; };
    return part(cx) | (part(cy) << 21) | (part(cz) << 42);
}

bool TexelSurface::covered(int x, int y) const { return at(x, y).normal != glm::vec3(0.0f); }

TexelSurface::TexelSurface(const Mesh& mesh, int size) : size_(std::max(size, 1)) {
    points_.assign(static_cast<size_t>(size_) * size_, TexelPoint{});
    std::vector<uint8_t> hits(points_.size(), 0);
    const float n = static_cast<float>(size_);
    for (size_t tri = 0; tri + 2 < mesh.indices.size(); tri += 3) {
        const Vertex* v[3] = {&mesh.vertices[mesh.indices[tri]], &mesh.vertices[mesh.indices[tri + 1]],
                              &mesh.vertices[mesh.indices[tri + 2]]};
        // Texel space: x = s n, y = (1 - t) n (row 0 at the top), texel centres at +0.5.
        glm::vec2 q[3];
        for (int i = 0; i < 3; ++i) q[i] = glm::vec2(v[i]->uv.x * n, (1.0f - v[i]->uv.y) * n);
        const float area = (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (q[1].y - q[0].y);
        if (std::abs(area) < 1e-12f) continue;
        const float lo_x = std::min({q[0].x, q[1].x, q[2].x}), hi_x = std::max({q[0].x, q[1].x, q[2].x});
        const float lo_y = std::min({q[0].y, q[1].y, q[2].y}), hi_y = std::max({q[0].y, q[1].y, q[2].y});
        // A triangle wider than the map (a degenerate wrap) is skipped, not drawn n times.
        if (hi_x - lo_x > n || hi_y - lo_y > n) continue;
        for (int y = static_cast<int>(std::ceil(lo_y - 0.5f)); y + 0.5f <= hi_y; ++y)
            for (int x = static_cast<int>(std::ceil(lo_x - 0.5f)); x + 0.5f <= hi_x; ++x) {
                const glm::vec2 c(x + 0.5f, y + 0.5f);
                const float w1 = ((c.x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (c.y - q[0].y)) / area;
                const float w2 = ((q[1].x - q[0].x) * (c.y - q[0].y) - (c.x - q[0].x) * (q[1].y - q[0].y)) / area;
                const float w0 = 1.0f - w1 - w2;
                if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
                const int wx = ((x % size_) + size_) % size_, wy = ((y % size_) + size_) % size_;
                const size_t i = static_cast<size_t>(wy) * size_ + wx;
                if (hits[i]++ > 0) continue;  // the first triangle keeps the texel
                TexelPoint& p = points_[i];
                p.position = w0 * v[0]->position + w1 * v[1]->position + w2 * v[2]->position;
                p.normal = glm::normalize(w0 * v[0]->normal + w1 * v[1]->normal + w2 * v[2]->normal);
                glm::vec3 t = glm::vec3(w0 * v[0]->tangent + w1 * v[1]->tangent + w2 * v[2]->tangent);
                t -= p.normal * glm::dot(p.normal, t);
                const float len = glm::length(t);
                p.tangent = len > 1e-8f ? t / len : glm::vec3(0.0f);
                p.bitangent = v[0]->tangent.w * glm::cross(p.normal, p.tangent);
            }
    }
    for (size_t i = 0; i < points_.size(); ++i) {
        if (hits[i] == 0) continue;
        ++covered_;
        if (hits[i] > 1) ++overlapping_;
        const glm::vec3& p = points_[i].position;
        grid_[cell_key(cell_of(p.x), cell_of(p.y), cell_of(p.z))].push_back(static_cast<uint32_t>(i));
    }
}

glm::vec3 TexelSurface::nearest_point(glm::vec3 p) const {
    // Rings of cells outwards until a point is found and no nearer one can lie further
    // out, while the rings are small; a point far from the model (a strokes file may
    // name one 100 away) instead looks at every occupied cell, nearest boxes first
    // pruned: a cube of cells that far would be millions of lookups.
    float best = std::numeric_limits<float>::max();
    glm::vec3 found = p;
    auto take = [&](int, int, const TexelPoint& t, float d) {
        if (d < best) {
            best = d;
            found = t.position;
        }
    };
    for (float reach = kCell; reach <= 16.0f * kCell; reach *= 2.0f) {
        for_each_within(p, reach, take);
        if (best <= reach) return found;
    }
    auto coord = [](uint64_t key, int shift) { return static_cast<int>((key >> shift) & 0x1FFFFF) - (1 << 20); };
    for (const auto& [key, texels] : grid_) {
        const glm::vec3 lo(coord(key, 0) * kCell, coord(key, 21) * kCell, coord(key, 42) * kCell);
        const glm::vec3 out = glm::max(glm::max(lo - p, p - (lo + glm::vec3(kCell))), glm::vec3(0.0f));
        if (glm::dot(out, out) >= best * best) continue;
        for (uint32_t i : texels) take(0, 0, points_[i], glm::length(points_[i].position - p));
    }
    return found;
}

}  // namespace furlab
