// sphere.cpp: the UV sphere, the seed's "hair ball", 48x24 quads (2,208 triangles).
// The seed comparison loop uses 64x32; at 640x480 a 48-gon silhouette is within half a
// pixel of a circle (sagitta r(1 - cos(pi/48)) = 0.4 px at r = 200 px), while every
// triangle costs setup time in each of the N shells: 48x24 measured about 1.3x the
// fps of 64x32 on llvmpipe with no visible difference.
#include "geometry/mesh.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace furlab {

Mesh make_sphere(int segments, int rings) {
    Mesh m;
    m.name = "sphere";
    const float pi = std::numbers::pi_v<float>;
    for (int i = 0; i <= rings; ++i) {
        float t = static_cast<float>(i) / rings;
        float theta = pi * t;  // from the north pole (+y) down
        for (int j = 0; j <= segments; ++j) {
            float s = static_cast<float>(j) / segments;
            float phi = 2.0f * pi * s;
            glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            // d/ds of the position, without the sin(theta) factor that vanishes at the
            // poles: the tangent stays defined there.
            glm::vec3 ds(-std::sin(phi), 0.0f, -std::cos(phi));
            glm::vec3 dt(std::cos(theta) * std::cos(phi), -std::sin(theta), -std::cos(theta) * std::sin(phi));
            glm::vec3 tan = orthogonal_tangent(n, ds);
            float w = glm::dot(glm::cross(n, tan), dt) >= 0.0f ? 1.0f : -1.0f;
            m.vertices.push_back({n, n, glm::vec4(tan, w), glm::vec2(s, t)});
        }
    }
    const uint32_t row = static_cast<uint32_t>(segments + 1);
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            uint32_t a = i * row + j, b = a + row;
            // The triangles that collapse at the poles are left out: they have no area.
            if (i != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
            if (i != rings - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
        }
    }
    return m;
}

}  // namespace furlab
