// texel_surface.hpp: where each texel of a square map lies on the model: the surface
// point, normal and tangent frame under the texel's centre, found by rasterising every
// triangle in UV space (t = 0 at the bottom row, as the shaders read the maps; UVs past
// 0..1 wrap, as the repeating textures do). A brush paints every texel whose point is
// within its reach in 3D (brush.hpp), so a stroke runs across UV seams without a break
// and two islands are painted where they meet on the model; texels that two triangles
// cover (overlapping or mirrored UVs) are counted, for the warning that one stroke then
// paints two places. A grid over the points finds a dab's texels without looking at the
// rest. GL-free; not here: the brushes and the maps' values.
#pragma once

#include "geometry/mesh.hpp"

#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace furlab {

struct TexelPoint {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f};   // zero: no triangle covers the texel
    glm::vec3 tangent{0.0f};  // along +s, orthogonal to the normal
    glm::vec3 bitangent{0.0f};  // along +t
};

class TexelSurface {
public:
    // The map is size x size; its row 0 is the top one (an image file's), t = 1.
    TexelSurface(const Mesh& mesh, int size);
    int size() const { return size_; }
    const TexelPoint& at(int x, int y) const { return points_[static_cast<size_t>(y) * size_ + x]; }
    bool covered(int x, int y) const;
    // Texels covered by more than one triangle (overlapping or mirrored UVs).
    int overlapping() const { return overlapping_; }
    int covered_count() const { return covered_; }
    // Calls fn(x, y, point, distance) for every covered texel within `radius` of `center`.
    template <class Fn> void for_each_within(glm::vec3 center, float radius, Fn&& fn) const;
    // The covered texel's point nearest to `p` (its position), for snapping a stroke's
    // points to the surface; `p` itself when nothing is covered.
    glm::vec3 nearest_point(glm::vec3 p) const;

private:
    static constexpr float kCell = 0.05f;  // the grid's cell, in model units (radius 1)
    static int cell_of(float v) { return static_cast<int>(std::floor(v / kCell)); }
    uint64_t cell_key(int cx, int cy, int cz) const;
    int size_;
    std::vector<TexelPoint> points_;
    std::unordered_map<uint64_t, std::vector<uint32_t>> grid_;
    int overlapping_ = 0, covered_ = 0;
};

template <class Fn> void TexelSurface::for_each_within(glm::vec3 center, float radius, Fn&& fn) const {
    const float r2 = radius * radius;
    auto cell = &TexelSurface::cell_of;
    for (int cz = cell(center.z - radius); cz <= cell(center.z + radius); ++cz)
        for (int cy = cell(center.y - radius); cy <= cell(center.y + radius); ++cy)
            for (int cx = cell(center.x - radius); cx <= cell(center.x + radius); ++cx) {
                auto it = grid_.find(cell_key(cx, cy, cz));
                if (it == grid_.end()) continue;
                for (uint32_t i : it->second) {
                    const TexelPoint& p = points_[i];
                    const glm::vec3 d = p.position - center;
                    const float dd = d.x * d.x + d.y * d.y + d.z * d.z;
                    if (dd <= r2) fn(static_cast<int>(i % size_), static_cast<int>(i / size_), p, std::sqrt(dd));
                }
            }
}

}  // namespace furlab
