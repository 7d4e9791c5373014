// fill.cpp: the surface fills (see header).
#include "groom/fill.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace furlab {
namespace {
constexpr struct {
    FillKind kind;
    const char* name;
} kFills[] = {{FillKind::height, "height"},
              {FillKind::facing_up, "facing_up"},
              {FillKind::facing_down, "facing_down"},
              {FillKind::curvature, "curvature"},
              {FillKind::distance, "distance"}};

// The surface's bending at a texel, from its neighbours in the map (within its UV
// island): how fast the normal turns along the surface, positive where convex.
float curvature_at(const TexelSurface& s, int x, int y) {
    const int n = s.size();
    float sum = 0.0f;
    int count = 0;
    const TexelPoint& c = s.at(x, y);
    for (auto [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{-1, 0}, std::pair{0, -1}}) {
        const int nx = (x + dx + n) % n, ny = (y + dy + n) % n;
        if (!s.covered(nx, ny)) continue;
        const TexelPoint& q = s.at(nx, ny);
        const glm::vec3 dp = q.position - c.position;
        const float len2 = glm::dot(dp, dp);
        if (len2 < 1e-12f) continue;
        sum += glm::dot(q.normal - c.normal, dp) / len2;
        ++count;
    }
    return count ? sum / static_cast<float>(count) : 0.0f;
}
}  // namespace

bool fill_from_name(std::string_view name, FillKind& out) {
    for (const auto& f : kFills)
        if (name == f.name) {
            out = f.kind;
            return true;
        }
    return false;
}

const char* fill_name(FillKind k) {
    for (const auto& f : kFills)
        if (f.kind == k) return f.name;
    return "?";
}

TexelRect apply_fill(GroomMaps& maps, const TexelSurface& surface, const Fill& fill) {
    TexelRect changed;
    if (maps.size != surface.size() || fill.map == GroomMap::comb) return changed;
    const int n = surface.size();
    // Each covered texel's measure, then its range over the model.
    std::vector<float> measure(static_cast<size_t>(n) * n, 0.0f);
    std::vector<float> seen;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            if (!surface.covered(x, y)) continue;
            const TexelPoint& p = surface.at(x, y);
            float m = 0.0f;
            switch (fill.kind) {
            case FillKind::height: m = p.position.y; break;
            case FillKind::facing_up: m = 0.5f + 0.5f * p.normal.y; break;
            case FillKind::facing_down: m = 0.5f - 0.5f * p.normal.y; break;
            case FillKind::curvature: m = curvature_at(surface, x, y); break;
            case FillKind::distance: m = glm::length(p.position - fill.from) / std::max(fill.radius, 1e-4f); break;
            }
            measure[static_cast<size_t>(y) * n + x] = m;
            seen.push_back(m);
        }
    if (seen.empty()) return changed;
    float lo = 0.0f, hi = 1.0f;  // facing and distance are 0..1 as they are
    if (fill.kind == FillKind::height) {
        lo = *std::min_element(seen.begin(), seen.end());
        hi = *std::max_element(seen.begin(), seen.end());
    } else if (fill.kind == FillKind::curvature) {
        // The spread of most of the surface, not its sharpest creases.
        std::sort(seen.begin(), seen.end());
        lo = seen[seen.size() * 5 / 100];
        hi = seen[seen.size() * 95 / 100];
    }
    ensure_map(maps, fill.map);
    Image& img = maps.of(fill.map);
    const float strength = std::clamp(fill.strength, 0.0f, 1.0f);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            if (!surface.covered(x, y)) continue;
            const float t = hi > lo ? std::clamp((measure[static_cast<size_t>(y) * n + x] - lo) / (hi - lo), 0.0f, 1.0f)
                                    : 0.0f;
            const float want = 255.0f * std::clamp(fill.low + (fill.high - fill.low) * t, 0.0f, 1.0f);
            uint8_t* px = img.at(x, y);
            const uint8_t before = px[0];
            const uint8_t v = static_cast<uint8_t>(std::lround(std::clamp(px[0] + (want - px[0]) * strength, 0.0f, 255.0f)));
            px[0] = px[1] = px[2] = v;
            if (v != before) changed.add(x, y);
        }
    return changed;
}

}  // namespace furlab
