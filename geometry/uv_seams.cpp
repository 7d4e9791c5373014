// uv_seams.cpp: the seam measurement of uv_seams.hpp. Edges are keyed by welded
// positions (the importer splits vertices wherever (s, t) differ), so an edge whose
// two faces reach it through different vertices with different (s, t) is a seam.
// Not here: any change to the mesh, or the renderer's own sampling.
#include "geometry/uv_seams.hpp"

#include "params/fur_params.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace furlab {

namespace {

// The value the seed's thresholds compare: |sin(2 f_s s) + sin(f t)| / sqrt(f).
struct FurValue {
    float f, fs;
    float operator()(glm::vec2 uv) const {
        return std::abs(std::sin(2.0f * fs * uv.x) + std::sin(f * uv.y)) / std::sqrt(f);
    }
};

// Surface length per unit of (s, t) on one face: sqrt(surface area / texture area);
// 0 for a face whose texture area is zero (it has no strand size).
float strand_size(const Mesh& m, size_t face) {
    const Vertex& a = m.vertices[m.indices[3 * face]];
    const Vertex& b = m.vertices[m.indices[3 * face + 1]];
    const Vertex& c = m.vertices[m.indices[3 * face + 2]];
    float area = 0.5f * glm::length(glm::cross(b.position - a.position, c.position - a.position));
    glm::vec2 u = b.uv - a.uv, v = c.uv - a.uv;
    float uv_area = 0.5f * std::abs(u.x * v.y - u.y * v.x);
    return uv_area > 1e-20f ? std::sqrt(area / uv_area) : 0.0f;
}

// The value at fraction `q` of the samples sorted by weight.
float weighted_quantile(std::vector<std::pair<float, float>> v, float q) {
    if (v.empty()) return 1.0f;
    std::sort(v.begin(), v.end());
    float total = 0;
    for (auto& [x, w] : v) total += w;
    float acc = 0;
    for (auto& [x, w] : v) {
        acc += w;
        if (acc >= q * total) return x;
    }
    return v.back().first;
}

}  // namespace

SeamReport measure_uv_seams(const Mesh& mesh, float frequency) {
    SeamReport r;
    const FurValue value{frequency, wrapped_s_frequency(frequency)};
    // On the 1e-5 grid: a generated mesh's seam copies differ by rounding.
    const std::vector<uint32_t> weld = weld_positions(mesh);

    // Each welded edge: the faces' own vertex pairs, oriented by welded id.
    struct Side {
        uint32_t a, b;
        size_t face;
    };
    std::map<std::pair<uint32_t, uint32_t>, std::vector<Side>> edges;
    const size_t faces = mesh.triangle_count();
    for (size_t f = 0; f < faces; ++f)
        for (int k = 0; k < 3; ++k) {
            uint32_t a = mesh.indices[3 * f + k], b = mesh.indices[3 * f + (k + 1) % 3];
            if (weld[a] > weld[b]) std::swap(a, b);
            edges[{weld[a], weld[b]}].push_back({a, b, f});
        }

    std::vector<float> size(faces);
    std::vector<std::pair<float, float>> sizes_by_area, jumps;
    for (size_t f = 0; f < faces; ++f) {
        size[f] = strand_size(mesh, f);
        const Vertex& a = mesh.vertices[mesh.indices[3 * f]];
        float area = 0.5f * glm::length(glm::cross(mesh.vertices[mesh.indices[3 * f + 1]].position - a.position,
                                                   mesh.vertices[mesh.indices[3 * f + 2]].position - a.position));
        if (size[f] > 0) sizes_by_area.push_back({size[f], area});
    }

    constexpr int kSamples = 8;
    double length_all = 0, length_seam = 0, length_continuous = 0, seam_diff = 0;
    std::vector<glm::vec2> probe;  // (s, t) at the edge samples, for the unrelated pairs
    for (const auto& [key, sides] : edges) {
        if (sides.size() != 2) continue;
        const Side &p = sides[0], &q = sides[1];
        const Mesh& m = mesh;
        float len = glm::length(m.vertices[p.b].position - m.vertices[p.a].position);
        ++r.edges;
        length_all += len;
        glm::vec2 pa = m.vertices[p.a].uv, pb = m.vertices[p.b].uv, qa = m.vertices[q.a].uv, qb = m.vertices[q.b].uv;
        bool same_a = glm::length(pa - qa) < 1e-6f, same_b = glm::length(pb - qb) < 1e-6f;
        if (same_a && same_b) continue;
        // One end shared: a fan round a point where (s, t) is singular (the sphere's
        // poles, a cone's tip). The pattern converges there whatever the UVs; not a seam.
        if (same_a || same_b) {
            ++r.pole_edges;
            continue;
        }
        ++r.seam_edges;
        length_seam += len;
        double diff = 0;
        bool continuous = true;
        for (int i = 0; i < kSamples; ++i) {
            float x = (i + 0.5f) / kSamples;
            glm::vec2 u = pa + x * (pb - pa), v = qa + x * (qb - qa);
            float d = std::abs(value(u) - value(v));
            diff += d / kSamples;
            continuous = continuous && d < 0.02f * value(u) + 1e-3f;
            probe.push_back(u);
        }
        seam_diff += diff * len;
        if (continuous) length_continuous += len;
        if (size[p.face] > 0 && size[q.face] > 0)
            jumps.push_back({std::max(size[p.face], size[q.face]) / std::min(size[p.face], size[q.face]), len});
    }
    if (length_all > 0) r.seam_length_fraction = static_cast<float>(length_seam / length_all);
    if (length_seam > 0) {
        r.continuous_fraction = static_cast<float>(length_continuous / length_seam);
        // Unrelated pairs: each probe against one far along the list (a fixed stride,
        // so the figure is the same on every run).
        double unrelated = 0;
        const size_t n = probe.size(), stride = n / 2 + 1;
        for (size_t i = 0; i < n; ++i) unrelated += std::abs(value(probe[i]) - value(probe[(i * 7919 + stride) % n]));
        unrelated /= static_cast<double>(n);
        if (unrelated > 0) r.pattern_break = static_cast<float>(seam_diff / length_seam / unrelated);
    }
    r.size_jump_median = weighted_quantile(jumps, 0.5f);
    r.size_jump_p90 = weighted_quantile(jumps, 0.9f);
    float lo = weighted_quantile(sizes_by_area, 0.1f), hi = weighted_quantile(sizes_by_area, 0.9f);
    r.size_spread = lo > 0 ? hi / lo : 1.0f;
    return r;
}

}  // namespace furlab
