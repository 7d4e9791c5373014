// teapot.cpp: tessellates Newell's 32 Bezier patches into a Mesh. Three things make
// the result fit for fur: outward normals that are never NaN (the lid top and the base
// centre are patch rows collapsed to one point, where the patch derivative vanishes),
// smooth normals across patch seams (welded by position), and texture coordinates
// scaled by each patch's size so strands are the same size everywhere.
#include "renderer/mesh.hpp"
#include "renderer/teapot_data.hpp"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace furlab {
namespace {

// Newell's frame is z up and about 6.5 wide; ours is y up with the model centred,
// scaled so the body's radius is 1 like the sphere's: the same fur length and
// frequency then give the same strands on both.
constexpr float kScale = 0.5f;
glm::vec3 to_model(const std::array<float, 3>& p) {
    // (x, y, z) -> (x, z, -y) is a rotation, so the patch orientation is kept.
    return glm::vec3(p[0] - 0.2625f, p[2] - 1.575f, -p[1]) * kScale;
}

void bernstein(float t, float b[4], float d[4]) {
    float s = 1.0f - t;
    b[0] = s * s * s;
    b[1] = 3 * t * s * s;
    b[2] = 3 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3 * s * s;
    d[1] = 3 * s * s - 6 * t * s;
    d[2] = 6 * t * s - 3 * t * t;
    d[3] = 3 * t * t;
}

struct PatchSample {
    glm::vec3 p, du, dv;
};

PatchSample eval(const std::array<glm::vec3, 16>& cp, float u, float v) {
    float bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    PatchSample s{glm::vec3(0), glm::vec3(0), glm::vec3(0)};
    // Row index i follows u, column index j follows v.
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const glm::vec3& c = cp[static_cast<size_t>(i * 4 + j)];
            s.p += c * bu[i] * bv[j];
            s.du += c * du[i] * bv[j];
            s.dv += c * bu[i] * dv[j];
        }
    return s;
}

// Derivatives at (u, v), taken a little inside the patch where one of them vanishes
// (a row collapsed to a point): the limit direction is what the surface has there.
PatchSample eval_nondegenerate(const std::array<glm::vec3, 16>& cp, float u, float v) {
    PatchSample s = eval(cp, u, v);
    const float eps = 1e-3f;
    float nu = u < 0.5f ? u + eps : u - eps;
    float nv = v < 0.5f ? v + eps : v - eps;
    if (glm::length(s.du) < 1e-5f) s.du = eval(cp, u, nv).du;
    if (glm::length(s.dv) < 1e-5f) s.dv = eval(cp, nu, v).dv;
    if (glm::length(glm::cross(s.du, s.dv)) < 1e-9f) {
        PatchSample in = eval(cp, nu, nv);
        s.du = in.du;
        s.dv = in.dv;
    }
    return s;
}

}  // namespace

Mesh make_teapot(int n) {
    Mesh m;
    m.name = "teapot";
    const float two_pi = 2.0f * std::numbers::pi_v<float>;
    const float pi = std::numbers::pi_v<float>;

    for (const auto& patch : teapot_data::kPatches) {
        std::array<glm::vec3, 16> cp;
        for (size_t k = 0; k < 16; ++k) cp[k] = to_model(teapot_data::kPoints[static_cast<size_t>(patch[k])]);

        // Mean arc length of the patch along u and along v, measured on the grid.
        std::vector<PatchSample> grid;
        grid.reserve(static_cast<size_t>((n + 1) * (n + 1)));
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j)
                grid.push_back(eval_nondegenerate(cp, static_cast<float>(i) / n, static_cast<float>(j) / n));
        float len_u = 0, len_v = 0;
        for (int k = 0; k <= n; ++k)
            for (int l = 0; l < n; ++l) {
                len_u += glm::length(grid[(l + 1) * (n + 1) + k].p - grid[l * (n + 1) + k].p);
                len_v += glm::length(grid[k * (n + 1) + l + 1].p - grid[k * (n + 1) + l].p);
            }
        len_u /= (n + 1);
        len_v /= (n + 1);

        const uint32_t base = static_cast<uint32_t>(m.vertices.size());
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                const PatchSample& s = grid[static_cast<size_t>(i * (n + 1) + j)];
                float u = static_cast<float>(i) / n, v = static_cast<float>(j) / n;
                // Newell's patches are wound so that du x dv points inwards; flip it.
                glm::vec3 normal = glm::normalize(glm::cross(s.dv, s.du));
                glm::vec3 tan = orthogonal_tangent(normal, s.du);
                float w = glm::dot(glm::cross(normal, tan), s.dv) >= 0.0f ? 1.0f : -1.0f;
                // Same texture units per model unit as the unit sphere: s spans its
                // circumference (2 pi), t its half circumference (pi).
                glm::vec2 uv(u * len_u / two_pi, v * len_v / pi);
                m.vertices.push_back({s.p, normal, glm::vec4(tan, w), uv});
            }
        const uint32_t row = static_cast<uint32_t>(n + 1);
        auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
            glm::vec3 e1 = m.vertices[b].position - m.vertices[a].position;
            glm::vec3 e2 = m.vertices[c].position - m.vertices[a].position;
            // Collapsed rows make zero-area triangles (up to float noise in the Bezier
            // sums, about 1e-9 here; real triangles are above 1e-5): drop them.
            if (glm::length(glm::cross(e1, e2)) < 1e-7f) return;
            m.indices.insert(m.indices.end(), {a, b, c});
        };
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                uint32_t a = base + i * row + j, b = a + row;
                // Counter-clockwise around the (flipped) outward normal.
                add(a, a + 1, b);
                add(a + 1, b + 1, b);
            }
    }

    // Weld normals across seams: vertices at one position whose normals roughly agree
    // share their average, so patch borders shade smoothly; creases (the handle
    // meeting the body) stay sharp.
    std::map<std::tuple<long, long, long>, std::vector<uint32_t>> at;
    for (uint32_t k = 0; k < m.vertices.size(); ++k) {
        glm::vec3 p = m.vertices[k].position * 1e4f;
        at[{std::lround(p.x), std::lround(p.y), std::lround(p.z)}].push_back(k);
    }
    std::vector<glm::vec3> welded(m.vertices.size());
    for (const auto& [key, group] : at)
        for (uint32_t k : group) {
            glm::vec3 sum(0);
            for (uint32_t o : group)
                if (glm::dot(m.vertices[k].normal, m.vertices[o].normal) > 0.3f) sum += m.vertices[o].normal;
            welded[k] = glm::normalize(sum);
        }
    for (uint32_t k = 0; k < m.vertices.size(); ++k) {
        Vertex& v = m.vertices[k];
        v.normal = welded[k];
        glm::vec3 t = orthogonal_tangent(v.normal, glm::vec3(v.tangent));
        v.tangent = glm::vec4(t, v.tangent.w);
    }
    return m;
}

}  // namespace furlab
