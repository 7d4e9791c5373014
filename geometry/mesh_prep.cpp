// mesh_prep.cpp: turns what assimp read into a Mesh fit for fur (mesh_import.hpp):
// validation, degenerate triangles out, centring and scaling, smooth normals welded
// by position, automatic UVs where the file has no usable ones, tangents from the
// UVs. Not here: reading files (mesh_import.cpp).
//
// Why automatic UVs rather than triplanar shading for UV-less models: a box
// projection chosen per triangle on the CPU costs nothing per fragment (a triplanar
// fur function evaluates the pattern three times, and the shells run it N times per
// pixel on llvmpipe), and every shader (shells, fins, the analytic normal tilt, which
// needs a tangent frame along +s) works on it unchanged. The price: the pattern breaks
// where two projection charts meet, and strands stretch up to 1.7x where the surface
// is tilted 55 degrees from its chart's axis.
#include "geometry/mesh_import.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace furlab {
namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The sphere's texture rate (mesh.hpp): s runs 1 round 2 pi, t 1 over pi.
constexpr float kSPerUnit = 0.5f / std::numbers::pi_v<float>;
constexpr float kTPerUnit = 1.0f / std::numbers::pi_v<float>;

}  // namespace

bool has_usable_uvs(const RawMesh& raw) {
    if (raw.uvs.size() != raw.positions.size()) return false;
    double area = 0;
    for (size_t t = 0; t + 2 < raw.indices.size(); t += 3) {
        glm::vec2 a = raw.uvs[raw.indices[t]], b = raw.uvs[raw.indices[t + 1]], c = raw.uvs[raw.indices[t + 2]];
        if (!std::isfinite(a.x + a.y + b.x + b.y + c.x + c.y)) return false;
        area += std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
    }
    return area > 1e-8;
}

std::optional<Mesh> prepare_mesh(RawMesh raw, std::string& error, Placement* placed) {
    const size_t nv = raw.positions.size();
    if (raw.indices.empty()) {
        error = nv ? "has vertices but no faces (points or lines only): no surface to grow fur on"
                   : "holds no mesh";
        return std::nullopt;
    }
    for (uint32_t i : raw.indices)
        if (i >= nv) {
            error = "a face refers to vertex " + std::to_string(i) + ", but there are only " + std::to_string(nv);
            return std::nullopt;
        }
    for (const glm::vec3& p : raw.positions)
        if (!finite(p)) {
            error = "has coordinates that are not finite numbers (NaN or infinity)";
            return std::nullopt;
        }
    // Centre the box and scale to a bounding sphere of radius 1, over the vertices
    // the faces use (stray vertices must not shrink the model).
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (uint32_t i : raw.indices) {
        lo = glm::min(lo, raw.positions[i]);
        hi = glm::max(hi, raw.positions[i]);
    }
    // In double: coordinates near float's limit (1e38) overflow a float length, which
    // was reported as "zero area".
    const glm::dvec3 centre = (glm::dvec3(lo) + glm::dvec3(hi)) * 0.5;
    double radius = 0;
    for (uint32_t i : raw.indices) radius = std::max(radius, glm::length(glm::dvec3(raw.positions[i]) - centre));
    if (!(radius > 0)) {
        error = "no surface to grow fur on (every point of its faces is the same point)";
        return std::nullopt;
    }
    for (glm::vec3& p : raw.positions) p = glm::vec3((glm::dvec3(p) - centre) / radius);
    if (placed) {
        placed->centre = centre;
        placed->radius = radius;
        placed->source.clear();
    }

    // Weld by position, exactly (mesh.hpp says why): for smooth normals across seams.
    const std::vector<uint32_t> weld = weld_positions(raw.positions, 0.0f);

    // Degenerate triangles (repeated points, zero area) out: no normal, no fur.
    std::vector<uint32_t> tris;
    std::vector<glm::vec3> face_n;
    tris.reserve(raw.indices.size());
    for (size_t t = 0; t < raw.indices.size(); t += 3) {
        uint32_t a = raw.indices[t], b = raw.indices[t + 1], c = raw.indices[t + 2];
        if (weld[a] == weld[b] || weld[b] == weld[c] || weld[a] == weld[c]) continue;
        glm::vec3 n = glm::cross(raw.positions[b] - raw.positions[a], raw.positions[c] - raw.positions[a]);
        float len = glm::length(n);
        if (!(len > 1e-12f)) continue;
        tris.insert(tris.end(), {a, b, c});
        face_n.push_back(n / len);
    }
    if (tris.empty()) {
        error = "no surface to grow fur on (every triangle has zero area)";
        return std::nullopt;
    }

    // Normals: the file's where it has them (and they are finite), else area-free
    // smooth normals summed over every face round the welded point.
    bool file_normals = raw.normals.size() == nv;
    for (size_t i = 0; file_normals && i < nv; ++i) file_normals = finite(raw.normals[i]) && glm::length(raw.normals[i]) > 0;
    std::vector<glm::vec3> normals(nv, glm::vec3(0));
    if (file_normals) {
        for (size_t i = 0; i < nv; ++i) normals[i] = glm::normalize(raw.normals[i]);
    } else {
        std::vector<glm::vec3> sum(nv, glm::vec3(0));
        for (size_t f = 0; f < face_n.size(); ++f)
            for (int k = 0; k < 3; ++k) sum[weld[tris[3 * f + k]]] += face_n[f];
        for (size_t i = 0; i < nv; ++i) {
            glm::vec3 s = sum[weld[i]];
            normals[i] = glm::length(s) > 1e-12f ? glm::normalize(s) : glm::vec3(0, 1, 0);
        }
    }

    Mesh m;
    if (has_usable_uvs(raw)) {
        m.vertices.resize(nv);
        for (size_t i = 0; i < nv; ++i) m.vertices[i] = {raw.positions[i], normals[i], glm::vec4(0), raw.uvs[i]};
        if (placed)
            for (uint32_t i = 0; i < nv; ++i) placed->source.push_back(i);
        m.indices = tris;
    } else {
        // Automatic UVs: each triangle projected along the axis its normal points
        // most along (six charts), at the sphere's texture rate; a vertex is split
        // per chart it lies in.
        std::unordered_map<uint64_t, uint32_t> split;
        for (size_t f = 0; f < face_n.size(); ++f) {
            glm::vec3 an = glm::abs(face_n[f]);
            int axis = an.x >= an.y && an.x >= an.z ? 0 : (an.y >= an.z ? 1 : 2);
            int chart = 2 * axis + (face_n[f][axis] < 0 ? 1 : 0);
            for (int k = 0; k < 3; ++k) {
                uint32_t i = tris[3 * f + k];
                auto [it, fresh] = split.emplace(uint64_t{i} * 6 + static_cast<uint64_t>(chart), static_cast<uint32_t>(m.vertices.size()));
                if (fresh) {
                    const glm::vec3& p = raw.positions[i];
                    glm::vec2 st = axis == 0 ? glm::vec2(p.z, p.y) : axis == 1 ? glm::vec2(p.x, p.z) : glm::vec2(p.x, p.y);
                    // Mirror on the negative side, so s runs the same way round the chart's outside.
                    if ((axis == 0) == (chart % 2 == 0)) st.x = -st.x;
                    m.vertices.push_back({p, normals[i], glm::vec4(0), st * glm::vec2(kSPerUnit, kTPerUnit) + 0.5f});
                    if (placed) placed->source.push_back(i);
                }
                m.indices.push_back(it->second);
            }
        }
    }

    // Tangents along +s, handedness from +t, summed per vertex (Lengyel's method).
    std::vector<glm::vec3> ds(m.vertices.size(), glm::vec3(0)), dt(m.vertices.size(), glm::vec3(0));
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const Vertex &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]], &c = m.vertices[m.indices[t + 2]];
        glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        glm::vec2 w1 = b.uv - a.uv, w2 = c.uv - a.uv;
        float det = w1.x * w2.y - w2.x * w1.y;
        if (std::abs(det) < 1e-20f) continue;
        glm::vec3 s = (e1 * w2.y - e2 * w1.y) / det, u = (e2 * w1.x - e1 * w2.x) / det;
        if (!finite(s) || !finite(u)) continue;
        for (int k = 0; k < 3; ++k) {
            ds[m.indices[t + k]] += s;
            dt[m.indices[t + k]] += u;
        }
    }
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        Vertex& v = m.vertices[i];
        glm::vec3 tan = orthogonal_tangent(v.normal, ds[i]);
        v.tangent = glm::vec4(tan, glm::dot(glm::cross(v.normal, tan), dt[i]) >= 0.0f ? 1.0f : -1.0f);
    }
    return m;
}

}  // namespace furlab
