// mesh_test.cpp: invariants of the built-in meshes: unit normals, tangents orthogonal
// to normals and along +s, outward winding, no NaN, expected triangle counts, the
// teapot's extent as Newell's control points imply, and the texture coordinates the
// fur function needs: no seam (the pattern runs on wherever two patches meet
// smoothly, and where the sphere's s wraps) and strands of the sphere's size.
#include "geometry/mesh.hpp"
#include "geometry/teapot_data.hpp"
#include "tests/fur_reference.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <tuple>
#include <vector>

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

// Per triangle, the phase rates of the fur function along s and along t (how fast
// 2 f_s s and f t change per model unit, in their steepest direction), divided by
// the rates on the sphere's equator (f/pi for both), with the triangle's area.
struct StrandRates {
    double along_s, along_t, area;
    size_t triangle;
};
std::vector<StrandRates> strand_rates(const Mesh& m) {
    std::vector<StrandRates> out;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const Vertex& a = m.vertices[m.indices[3 * t]];
        const Vertex& b = m.vertices[m.indices[3 * t + 1]];
        const Vertex& c = m.vertices[m.indices[3 * t + 2]];
        glm::dvec3 e1(b.position - a.position), e2(c.position - a.position), n = glm::cross(e1, e2);
        double n2 = glm::dot(n, n);
        if (n2 < 1e-18) continue;
        // The gradient of the linear function with values 0, d1, d2 at a, b, c.
        auto gradient = [&](double d1, double d2) { return (glm::cross(n, e2) * d1 + glm::cross(e1, n) * d2) / n2; };
        double gs = glm::length(gradient(b.uv.x - a.uv.x, c.uv.x - a.uv.x));
        double gt = glm::length(gradient(b.uv.y - a.uv.y, c.uv.y - a.uv.y));
        // 2 f s on the equator changes by 2 f / (2 pi) per model unit, f t by f / pi.
        out.push_back({2.0 * std::numbers::pi * gs, std::numbers::pi * gt, std::sqrt(n2) / 2, t});
    }
    return out;
}

// make_teapot lays the patches out in Newell's order, (n+1)^2 vertices each.
int teapot_patch(const Mesh& m, size_t triangle, int subdivisions = 10) {
    return static_cast<int>(m.indices[3 * triangle] / static_cast<uint32_t>((subdivisions + 1) * (subdivisions + 1)));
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
    // Strands must be the sphere's size: on the body (radius 0.75 to 1 about the axis,
    // like the sphere near its equator) both phase rates are the equator's within the
    // radius, and over the whole teapot the median strand is within 5% of it along t
    // and 1/radius finer round the axis at most, as on the body.
    Mesh m = make_teapot();
    std::vector<StrandRates> rates = strand_rates(m);
    double body_area = 0, body_s = 0, body_t = 0;
    for (const StrandRates& r : rates) {
        int patch = teapot_patch(m, r.triangle);
        if (patch < 4 || patch > 11) continue;
        body_area += r.area;
        body_s += r.along_s * r.area;
        body_t += r.along_t * r.area;
    }
    // Round the axis s goes once per turn like the sphere's, so strands are
    // 1/radius times finer: between 1 and 1/0.75.
    EXPECT_GT(body_s / body_area, 1.0);
    EXPECT_LT(body_s / body_area, 1.2);
    EXPECT_NEAR(body_t / body_area, 1.0, 0.03);
    auto median = [&](double StrandRates::*rate) {
        std::sort(rates.begin(), rates.end(), [&](const StrandRates& a, const StrandRates& b) { return a.*rate < b.*rate; });
        double total = 0, half = 0;
        for (const StrandRates& r : rates) total += r.area;
        for (const StrandRates& r : rates)
            if ((half += r.area) >= total / 2) return r.*rate;
        return 0.0;
    };
    EXPECT_GT(median(&StrandRates::along_s), 1.0);
    EXPECT_LT(median(&StrandRates::along_s), 1.2);
    EXPECT_NEAR(median(&StrandRates::along_t), 1.0, 0.05);
}

TEST(Teapot, StrandsAreTheSphereSizeAlmostEverywhere) {
    // Per triangle, both phase rates within [2/3, 3/2] of the sphere's equator, by
    // area. What cannot be: the base converges to its centre as the sphere does to
    // its poles (s must go once round it to run on from the body's; 14% of the area,
    // a quarter of it in range); the handle and spout make up the rest of their one
    // turn of s in a narrow band along their least-seen line (the band is out of
    // range by design, a fifth of the way round); the knob's neck and the lid next
    // to it. Measured: 83% of the whole teapot (the sphere itself: 75%, its rate
    // round being 1/sin(colatitude)), 93% without the base, rim and body 100%.
    // Before this parametrisation (each patch scaled on its own): 77%, seams at
    // every patch border.
    Mesh m = make_teapot();
    double total = 0, in = 0, total_but_base = 0, in_but_base = 0, body = 0, body_in = 0;
    const double bins[] = {0.0, 0.5, 0.67, 0.8, 0.9, 1.1, 1.25, 1.5, 2.0, 3.0, 1e30};
    double hist_s[10] = {}, hist_t[10] = {};
    for (const StrandRates& r : strand_rates(m)) {
        bool ok = r.along_s >= 2.0 / 3 && r.along_s <= 1.5 && r.along_t >= 2.0 / 3 && r.along_t <= 1.5;
        int patch = teapot_patch(m, r.triangle);
        total += r.area;
        in += ok ? r.area : 0;
        if (patch < 28) {
            total_but_base += r.area;
            in_but_base += ok ? r.area : 0;
        }
        if (patch < 12) {  // rim and body
            body += r.area;
            body_in += ok ? r.area : 0;
        }
        for (int k = 0; k < 10; ++k) {
            if (r.along_s >= bins[k] && r.along_s < bins[k + 1]) hist_s[k] += r.area;
            if (r.along_t >= bins[k] && r.along_t < bins[k + 1]) hist_t[k] += r.area;
        }
    }
    std::printf("[ figures  ] area with both rates in [0.67, 1.5]: %.1f%% (without the base %.1f%%, rim and body %.1f%%)\n",
                100 * in / total, 100 * in_but_base / total_but_base, 100 * body_in / body);
    for (auto [name, hist] : {std::pair{"along s", hist_s}, std::pair{"along t", hist_t}}) {
        std::printf("[ figures  ] %s:", name);
        for (int k = 0; k < 10; ++k) std::printf(" [%g,%g) %.1f%%", bins[k], k == 9 ? INFINITY : bins[k + 1], 100 * hist[k] / total);
        std::printf("\n");
    }
    EXPECT_GT(in / total, 0.80);
    EXPECT_GT(in_but_base / total_but_base, 0.91);
    EXPECT_GT(body_in / body, 0.99);
}

TEST(Teapot, PatternRunsOnAcrossSmoothPatchBorders) {
    // Wherever two patches meet smoothly (the same point with the same welded normal;
    // the handle's ends on the body keep two normals, a crease), the fur function's
    // phases must agree, s modulo its period 1: no seam. The one exception is the
    // base centre, where every angle round the axis meets (the sphere's poles do the
    // same).
    Mesh m = make_teapot();
    Bounds box = m.bounds();
    std::map<std::tuple<long, long, long>, std::vector<uint32_t>> at;
    for (uint32_t k = 0; k < m.vertices.size(); ++k) {
        glm::vec3 p = m.vertices[k].position * 1e4f;
        at[{std::lround(p.x), std::lround(p.y), std::lround(p.z)}].push_back(k);
    }
    size_t pairs = 0, creases = 0;
    double worst = 0;
    for (const auto& [key, group] : at)
        for (size_t i = 0; i < group.size(); ++i)
            for (size_t j = i + 1; j < group.size(); ++j) {
                const Vertex &a = m.vertices[group[i]], &b = m.vertices[group[j]];
                if (glm::dot(a.normal, b.normal) < 0.9999f) {
                    ++creases;
                    continue;
                }
                bool base_centre = std::abs(a.position.y - box.min.y) < 1e-4f &&
                                   std::abs(a.position.x + 0.2625f / 2) < 1e-4f && std::abs(a.position.z) < 1e-4f;
                if (base_centre) continue;
                ++pairs;
                for (float f : {250.0f, 1000.0f, 2000.0f}) {
                    double gap = phase_gap(a.uv, b.uv, f);
                    worst = std::max(worst, gap);
                    EXPECT_LT(gap, 0.01) << "f " << f << " at " << a.position.x << ", " << a.position.y << ", "
                                          << a.position.z << ": uv " << a.uv.x << ", " << a.uv.y << " against "
                                          << b.uv.x << ", " << b.uv.y;
                }
            }
    std::printf("[ figures  ] %zu vertex pairs on smooth patch borders, worst phase gap %.2g rad (f up to 2000); %zu on creases\n",
                pairs, worst, creases);
    // Every border: 4 rings of 4 patches (rim, bodies, bottom), 2 of the lid, the
    // tubes' halves and segments, each 11 points a side.
    EXPECT_GT(pairs, 900u);
}
