// teapot_frame.cpp: the teapot's triangles and its tangent frames: d position / d s
// and d t summed per vertex over its triangles (so the frame follows the texture,
// whichever way a group's coordinates run), then normals and texture directions
// welded across patch seams. Positions and texture coordinates come in made.
#include "geometry/teapot_parts.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace furlab::teapot_parts {

std::vector<glm::vec3> add_triangles(Mesh& m, int n) {
    const size_t per_patch = static_cast<size_t>((n + 1) * (n + 1));
    // Per vertex, d position / d s and d position / d t summed over its triangles
    // (weighted by area): the tangent frame follows the texture, whichever way each
    // group's s and t run over the patch. The first sum is kept in the tangent until
    // the frame is made (one temporary array less: the benchmark's allocator then
    // keeps its pages between teapots).
    std::vector<glm::vec3> dp_dt(m.vertices.size(), glm::vec3(0));
    m.indices.reserve(32 * static_cast<size_t>(n * n) * 6);
    const uint32_t row = static_cast<uint32_t>(n + 1);
    for (size_t p = 0; p < 32; ++p) {
        const uint32_t base = static_cast<uint32_t>(p * per_patch);
        auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
            const Vertex &va = m.vertices[a], &vb = m.vertices[b], &vc = m.vertices[c];
            glm::vec3 e1 = vb.position - va.position, e2 = vc.position - va.position;
            // Collapsed rows make zero-area triangles (up to float noise in the Bezier
            // sums, about 1e-9 here; real triangles are above 1e-5): drop them.
            float area2 = glm::length(glm::cross(e1, e2));
            if (area2 < 1e-7f) return;
            m.indices.insert(m.indices.end(), {a, b, c});
            glm::vec2 d1 = vb.uv - va.uv, d2 = vc.uv - va.uv;
            float det = d1.x * d2.y - d1.y * d2.x;
            if (std::abs(det) < 1e-20f) return;
            glm::vec3 ds = (e1 * d2.y - e2 * d1.y) / det, dt = (e2 * d1.x - e1 * d2.x) / det;
            float ls = glm::length(ds), lt = glm::length(dt);
            for (uint32_t v : {a, b, c}) {
                if (ls > 0) m.vertices[v].tangent += glm::vec4(ds * (area2 / ls), 0.0f);
                if (lt > 0) dp_dt[v] += dt * (area2 / lt);
            }
        };
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                uint32_t a = base + i * row + j, b = a + row;
                // Counter-clockwise around the (flipped) outward normal.
                add(a, a + 1, b);
                add(a + 1, b + 1, b);
            }
    }
    return dp_dt;
}

void weld_seams(Mesh& m, int n, const std::vector<glm::vec3>& dp_dt) {
    const size_t per_patch = static_cast<size_t>((n + 1) * (n + 1));
    const uint32_t row = static_cast<uint32_t>(n + 1);
    // Weld normals across seams: vertices at one position whose normals roughly agree
    // share their average, so patch borders shade smoothly; creases (the handle
    // meeting the body) stay sharp. Where the texture runs on across the seam too (the
    // same s, modulo its period 1, and t) the texture directions are shared likewise,
    // so the strands' lean does not change at a patch border either.
    auto frame = [&](Vertex& v, glm::vec3 normal, glm::vec3 ds, glm::vec3 dt) {
        v.normal = glm::normalize(normal);
        glm::vec3 t = orthogonal_tangent(v.normal, ds);
        v.tangent = glm::vec4(t, glm::dot(glm::cross(v.normal, t), dt) >= 0.0f ? 1.0f : -1.0f);
    };
    // Only a patch's border rows and columns can lie on another patch; the rest are
    // points of their own. The borders are sorted by their position on a 1e-4 grid
    // packed into one integer (the model lies within +-2 units: 16 bits a coordinate
    // hold it), and a run of equal keys is one point. (A map of every vertex took
    // most of the tessellation's time.)
    std::vector<std::pair<uint64_t, uint32_t>> keys;
    keys.reserve(32 * static_cast<size_t>(4 * n));
    for (uint32_t k = 0; k < m.vertices.size(); ++k) {
        uint32_t i = k % static_cast<uint32_t>(per_patch) / row, j = k % row, last_row = static_cast<uint32_t>(n);
        Vertex& v = m.vertices[k];
        if (i != 0 && j != 0 && i != last_row && j != last_row) {
            frame(v, v.normal, glm::vec3(v.tangent), dp_dt[k]);
            continue;
        }
        glm::vec3 p = v.position * 1e4f;
        uint64_t key = 0;
        for (int c = 0; c < 3; ++c) key = (key << 16) | (static_cast<uint64_t>(std::lround(p[c]) + 32768) & 0xffffu);
        keys.emplace_back(key, k);
    }
    std::sort(keys.begin(), keys.end());
    // Each point's vertices are worked out from what they were and written once the
    // whole point is done.
    std::vector<std::pair<uint32_t, Vertex>> done;
    for (size_t first = 0, last; first < keys.size(); first = last) {
        for (last = first + 1; last < keys.size() && keys[last].first == keys[first].first; ++last) {
        }
        done.clear();
        for (size_t a = first; a < last; ++a) {
            const uint32_t k = keys[a].second;
            glm::vec3 sum(0), ds(0), dt(0);
            for (size_t b = first; b < last; ++b) {
                const uint32_t o = keys[b].second;
                if (glm::dot(m.vertices[k].normal, m.vertices[o].normal) <= 0.3f) continue;
                sum += m.vertices[o].normal;
                glm::vec2 d = m.vertices[k].uv - m.vertices[o].uv;
                if (std::abs(d.x - std::round(d.x)) < 1e-4f && std::abs(d.y) < 1e-4f) {
                    ds += glm::vec3(m.vertices[o].tangent);
                    dt += dp_dt[o];
                }
            }
            Vertex v = m.vertices[k];
            frame(v, sum, ds, dt);
            done.emplace_back(k, v);
        }
        for (const auto& [k, v] : done) m.vertices[k] = v;
    }
}

}  // namespace furlab::teapot_parts
