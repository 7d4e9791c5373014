// teapot_patches.cpp: evaluating Newell's bicubic Bezier patches (position and both
// derivatives, also where a row collapses to a point) and measuring a group's
// profile. The grouping itself and the texture coordinates are elsewhere
// (teapot_parts.hpp, teapot_uv.cpp).
#include "geometry/teapot_parts.hpp"

#include <glm/geometric.hpp>

namespace furlab::teapot_parts {
namespace {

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

float triangle_area(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return 0.5f * glm::length(glm::cross(b - a, c - a));
}

}  // namespace

glm::vec3 to_model(const std::array<float, 3>& p) {
    // (x, y, z) -> (x, z, -y) is a rotation, so the patch orientation is kept.
    return glm::vec3(p[0] - 0.2625f, p[2] - 1.575f, -p[1]) * kScale;
}

PatchSample eval(const ControlPoints& cp, float u, float v) {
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

PatchSample eval_nondegenerate(const ControlPoints& cp, float u, float v) {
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

ProfileSteps profile_steps(const Grid& g, std::span<const Ring> rings) {
    ProfileSteps out;
    const int n = g.n;
    for (const Ring& ring : rings)
        for (int q = 0; q < n; ++q) {
            int i0 = ring.reversed ? n - q : q, i1 = ring.reversed ? n - q - 1 : q + 1;
            double len = 0, area = 0;
            for (int k = 0; k < 4; ++k)
                for (int j = 0; j <= n; ++j) {
                    len += glm::length(g.at(ring.first + k, i1, j) - g.at(ring.first + k, i0, j));
                    if (j == n) continue;
                    const glm::vec3 &a = g.at(ring.first + k, i0, j), &b = g.at(ring.first + k, i1, j),
                                    &c = g.at(ring.first + k, i0, j + 1), &d = g.at(ring.first + k, i1, j + 1);
                    area += triangle_area(a, b, c) + triangle_area(c, b, d);
                }
            out.length.push_back(static_cast<float>(len / (4 * (n + 1))));
            out.area.push_back(static_cast<float>(area));
        }
    return out;
}

}  // namespace furlab::teapot_parts
