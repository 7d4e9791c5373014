// mesh_test.cpp: invariants of the built-in meshes: unit normals, tangents orthogonal
// to normals and along +s, outward winding, no NaN, expected triangle counts, the
// teapot's extent as Newell's control points imply, and that the fur function's
// pattern runs on where the sphere's s wraps.
#include "renderer/mesh.hpp"
#include "renderer/teapot_data.hpp"
#include "tests/fur_reference.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace furlab;

namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void expect_well_formed(const Mesh& m) {
    ASSERT_FALSE(m.vertices.empty());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
    for (const Vertex& v : m.vertices) {
        ASSERT_TRUE(finite(v.position));
        ASSERT_TRUE(finite(v.normal)) << m.name;
        ASSERT_TRUE(finite(glm::vec3(v.tangent))) << m.name;
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f) << m.name;
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f) << m.name;
        EXPECT_NEAR(glm::dot(v.normal, glm::vec3(v.tangent)), 0.0f, 1e-4f) << m.name;
        EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f) << m.name;
        EXPECT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
    }
}

struct FrameAgreement {
    size_t checked = 0, winding_ok = 0, tangent_ok = 0, binormal_ok = 0;
};

// Per triangle: does the winding agree with the vertex normals, and do T and
// B = w cross(N, T) point along the directions in which s and t grow?
FrameAgreement frame_agreement(const Mesh& m) {
    FrameAgreement r;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const Vertex& a = m.vertices[m.indices[3 * t]];
        const Vertex& b = m.vertices[m.indices[3 * t + 1]];
        const Vertex& c = m.vertices[m.indices[3 * t + 2]];
        glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        float det = d1.x * d2.y - d1.y * d2.x;
        glm::vec3 face = glm::cross(e1, e2);
        if (glm::length(face) < 1e-9f || std::abs(det) < 1e-12f) continue;
        ++r.checked;
        glm::vec3 n = a.normal + b.normal + c.normal;
        glm::vec3 tan = glm::vec3(a.tangent + b.tangent + c.tangent);
        glm::vec3 bin = a.tangent.w * glm::cross(a.normal, glm::vec3(a.tangent));
        glm::vec3 dp_ds = (e1 * d2.y - e2 * d1.y) / det;
        glm::vec3 dp_dt = (e2 * d1.x - e1 * d2.x) / det;
        r.winding_ok += glm::dot(face, n) > 0.0f;
        r.tangent_ok += glm::dot(glm::normalize(dp_ds), glm::normalize(tan)) > 0.5f;
        // Not 0.5: the spout tip's patches are skewed (u and v meet at about 60 degrees).
        r.binormal_ok += glm::dot(glm::normalize(dp_dt), bin) > 0.2f;
    }
    return r;
}

// How far the fur function's two phases, 2 f_s s and f t (f_s: f rounded to a
// multiple of pi, as the shader does), differ between two texture coordinates, in
// radians, modulo whole turns: 0 where the pattern runs on without a seam.
double phase_gap(glm::vec2 a, glm::vec2 b, float f) {
    const double two_pi = 2.0 * std::numbers::pi;
    auto wrapped = [&](double x) { return std::abs(x - two_pi * std::round(x / two_pi)); };
    double fs = test::wrapped_frequency(f);
    return std::max(wrapped(2.0 * fs * (static_cast<double>(a.x) - b.x)), wrapped(f * (static_cast<double>(a.y) - b.y)));
}

}  // namespace

TEST(Sphere, WellFormed) {
    Mesh m = make_sphere();
    expect_well_formed(m);
    // 48x24 quads, minus the 48 triangles that would collapse at each pole.
    EXPECT_EQ(m.triangle_count(), 48u * 24u * 2u - 2u * 48u);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-5f);
        EXPECT_GT(glm::dot(v.normal, v.position), 0.99f);  // outward
    }
}

TEST(Sphere, FrameFollowsTextureAndWindingIsOutward) {
    FrameAgreement r = frame_agreement(make_sphere());
    ASSERT_GT(r.checked, 2000u);
    EXPECT_EQ(r.winding_ok, r.checked);
    EXPECT_EQ(r.tangent_ok, r.checked);
    EXPECT_EQ(r.binormal_ok, r.checked);
}

TEST(Sphere, CellsAreSquareAtTheEquator) {
    // The seed's sin(2 f s) and sin(f t) only make round strands if one unit of s
    // spans twice the length of one unit of t: s goes round, t goes pole to pole.
    Mesh m = make_sphere();
    const Vertex& eq0 = m.vertices[12 * 49 + 0];
    const Vertex& eq1 = m.vertices[12 * 49 + 1];
    const Vertex& below = m.vertices[13 * 49 + 0];
    float s_rate = glm::length(eq1.position - eq0.position) / (eq1.uv.x - eq0.uv.x);
    float t_rate = glm::length(below.position - eq0.position) / (below.uv.y - eq0.uv.y);
    EXPECT_NEAR(s_rate / t_rate, 2.0f, 0.01f);
}

TEST(Sphere, PatternRunsOnAcrossTheMeridian) {
    // The first and last columns of the sphere are the meridian s = 0 and s = 1: the
    // same points with s one apart. 2 f s over one unit is a whole number of turns
    // only for the rounded f_s the shader uses; with f itself (the seed's formula) the
    // pattern jumps there, by 3.6 radians at the default f = 250.
    Mesh m = make_sphere();
    const int segments = 48, rings = 24;
    for (float f : {10.0f, 40.0f, 250.0f, 333.3f, 1000.0f, 2000.0f})
        for (int i = 0; i <= rings; ++i) {
            const Vertex& first = m.vertices[static_cast<size_t>(i * (segments + 1))];
            const Vertex& last = m.vertices[static_cast<size_t>(i * (segments + 1) + segments)];
            ASSERT_LT(glm::length(first.position - last.position), 1e-6f);
            ASSERT_FLOAT_EQ(last.uv.x - first.uv.x, 1.0f);
            EXPECT_LT(phase_gap(first.uv, last.uv, f), 1e-3) << "f " << f << " ring " << i;
            float t = first.uv.y;
            EXPECT_NEAR(test::seed_value(first.uv.x, t, f), test::seed_value(last.uv.x, t, f), 2e-3f)
                << "f " << f << " ring " << i;
        }
    // The rounding moves the s term's frequency by at most pi/2.
    for (float f : {10.0f, 250.0f, 2000.0f}) EXPECT_LE(std::abs(test::wrapped_frequency(f) - f), 1.5708f);
}

TEST(Teapot, WellFormedWithoutNaNAtCollapsedCorners) {
    Mesh m = make_teapot();
    expect_well_formed(m);
    // 32 patches of 10x10 quads; the 8 patches whose first row is one point (lid top,
    // base centre) lose the 10 triangles that would have no area.
    EXPECT_EQ(m.triangle_count(), 32u * 200u - 8u * 10u);
    // The vertices at the lid top and the base centre: normals straight up and down.
    Bounds b = m.bounds();
    int top = 0, bottom = 0;
    for (const Vertex& v : m.vertices) {
        if (std::abs(v.position.x + 0.2625f / 2) < 1e-4f && std::abs(v.position.z) < 1e-4f) {
            if (std::abs(v.position.y - b.max.y) < 1e-5f) {
                EXPECT_GT(v.normal.y, 0.999f);
                ++top;
            }
            if (std::abs(v.position.y - b.min.y) < 1e-5f) {
                EXPECT_LT(v.normal.y, -0.999f);
                ++bottom;
            }
        }
    }
    EXPECT_GT(top, 0);
    EXPECT_GT(bottom, 0);
}

TEST(Teapot, ExtentMatchesNewellData) {
    // A Bezier patch lies inside the hull of its control points and passes through its
    // four corners, so the mesh's box lies between those two boxes.
    auto to_model = [](const std::array<float, 3>& p) {
        return glm::vec3(p[0] - 0.2625f, p[2] - 1.575f, -p[1]) / 2.0f;
    };
    glm::vec3 hull_min(1e9f), hull_max(-1e9f), corner_min(1e9f), corner_max(-1e9f);
    for (const auto& patch : teapot_data::kPatches) {
        for (int k = 0; k < 16; ++k) {
            glm::vec3 p = to_model(teapot_data::kPoints[static_cast<size_t>(patch[static_cast<size_t>(k)])]);
            hull_min = glm::min(hull_min, p);
            hull_max = glm::max(hull_max, p);
            if (k == 0 || k == 3 || k == 12 || k == 15) {
                corner_min = glm::min(corner_min, p);
                corner_max = glm::max(corner_max, p);
            }
        }
    }
    Bounds b = make_teapot().bounds();
    for (int i = 0; i < 3; ++i) {
        EXPECT_GE(b.min[i], hull_min[i] - 1e-5f) << i;
        EXPECT_LE(b.max[i], hull_max[i] + 1e-5f) << i;
        EXPECT_LE(b.min[i], corner_min[i] + 1e-5f) << i;
        EXPECT_GE(b.max[i], corner_max[i] - 1e-5f) << i;
    }
    // Newell's teapot: base at z = 0 and lid knob at z = 3.15, body 4 wide (y +-2).
    EXPECT_NEAR(b.min.y, -1.575f / 2, 1e-4f);
    EXPECT_NEAR(b.max.y, 1.575f / 2, 1e-4f);
    EXPECT_NEAR(b.max.z - b.min.z, 4.0f / 2, 1e-3f);
}

TEST(Teapot, FrameFollowsTextureAndWindingIsOutward) {
    Mesh m = make_teapot();
    FrameAgreement r = frame_agreement(m);
    ASSERT_GT(r.checked, 6000u);
    EXPECT_EQ(r.winding_ok, r.checked);
    EXPECT_EQ(r.tangent_ok, r.checked);
    EXPECT_EQ(r.binormal_ok, r.checked);
    // Outward overall: the enclosed signed volume is positive (the teapot is almost
    // closed), and the body's normals point away from its axis.
    double volume = 0;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        glm::vec3 a = m.vertices[m.indices[3 * t]].position, b = m.vertices[m.indices[3 * t + 1]].position,
                  c = m.vertices[m.indices[3 * t + 2]].position;
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    EXPECT_GT(volume, 0.5);
}

TEST(Teapot, SameTextureScaleAsSphere) {
    // Strands must be the same size on every patch and on the sphere: texture units
    // per model unit along s are 1/(2 pi) and along t 1/pi on the sphere's equator.
    Mesh m = make_teapot();
    double uv_total = 0, area_total = 0;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const Vertex& a = m.vertices[m.indices[3 * t]];
        const Vertex& b = m.vertices[m.indices[3 * t + 1]];
        const Vertex& c = m.vertices[m.indices[3 * t + 2]];
        double area = glm::length(glm::cross(b.position - a.position, c.position - a.position)) / 2;
        glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        double uv_area = std::abs(d1.x * d2.y - d1.y * d2.x) / 2;
        uv_total += uv_area;
        area_total += area;
    }
    const double sphere_rate = 1.0 / (2.0 * M_PI * M_PI);
    EXPECT_NEAR(uv_total / area_total / sphere_rate, 1.0, 0.1);
}
