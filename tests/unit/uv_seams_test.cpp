// uv_seams_test.cpp: the seam measurement behind `furlab model`, on meshes whose seams
// are known: two UV islands meeting along one line, with the right island's (s, t)
// offset by a whole turn of the pattern (it runs on), by a fraction of one (it breaks)
// or scaled (strands change size); the sphere's meridian, which the rounded s
// frequency closes; and the command's output and errors.
#include "app/cli/commands.hpp"
#include "params/fur_params.hpp"
#include "geometry/mesh.hpp"
#include "geometry/uv_seams.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <numbers>
#include <sstream>

using namespace furlab;

namespace {

// A square in the xz plane, x and z in [-1, 1], facing +y, made of two islands that
// meet along x = 0; each island is an n x n grid of quads. `right_uv` gives the right
// island's (s, t) from the left island's mapping at the same point.
Mesh two_islands(const std::function<glm::vec2(glm::vec2)>& right_uv, int n = 8) {
    Mesh m;
    auto left_uv = [](float x, float z) { return glm::vec2((x + 1) * 0.25f, (z + 1) * 0.25f); };
    for (int island = 0; island < 2; ++island) {
        uint32_t base = static_cast<uint32_t>(m.vertices.size());
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                float x = island - 1 + float(i) / n, z = -1 + 2.0f * j / n;
                glm::vec2 uv = left_uv(x, z);
                if (island == 1) uv = right_uv(uv);
                m.vertices.push_back({{x, 0, z}, {0, 1, 0}, {1, 0, 0, 1}, uv});
            }
        auto id = [&](int i, int j) { return base + static_cast<uint32_t>(i * (n + 1) + j); };
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                m.indices.insert(m.indices.end(), {id(i, j), id(i, j + 1), id(i + 1, j), id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)});
    }
    return m;
}

constexpr float kF = 250.0f;

}  // namespace

TEST(UvSeams, OneIslandHasNoSeam) {
    SeamReport r = measure_uv_seams(two_islands([](glm::vec2 uv) { return uv; }), kF);
    EXPECT_EQ(r.seam_edges, 0u);
    EXPECT_GT(r.edges, 0u);
    EXPECT_FLOAT_EQ(r.size_spread, 1.0f);
}

TEST(UvSeams, AnOffsetOfAWholeTurnRunsOnAndAFractionBreaks) {
    // s + 1: 2 f_s s turns a whole number of times more (f_s is a multiple of pi).
    SeamReport whole = measure_uv_seams(two_islands([](glm::vec2 uv) { return uv + glm::vec2(1, 0); }), kF);
    EXPECT_EQ(whole.seam_edges, 8u);
    // The seam is the line x = 0, 2 long, among 2 x (8 x 7 + 7 x 8 + 64 diagonals) edges.
    EXPECT_GT(whole.seam_length_fraction, 0.01f);
    EXPECT_LT(whole.seam_length_fraction, 0.05f);
    EXPECT_LT(whole.pattern_break, 0.05f);
    EXPECT_GT(whole.continuous_fraction, 0.99f);
    // A third of a strand period off: the pattern on the two sides is unrelated.
    const float third = std::numbers::pi_v<float> / wrapped_s_frequency(kF) / 3;
    SeamReport part = measure_uv_seams(two_islands([&](glm::vec2 uv) { return uv + glm::vec2(third, 0.37f); }), kF);
    EXPECT_EQ(part.seam_edges, 8u);
    EXPECT_GT(part.pattern_break, 0.5f);
    EXPECT_LT(part.continuous_fraction, 0.01f);
    EXPECT_FLOAT_EQ(part.size_jump_median, 1.0f);
}

TEST(UvSeams, AScaledIslandChangesTheStrandSize) {
    // The right island at twice the texture rate: its strands are half the size.
    SeamReport r = measure_uv_seams(two_islands([](glm::vec2 uv) { return (uv - glm::vec2(0.25f, 0)) * 2.0f; }), kF);
    EXPECT_EQ(r.seam_edges, 8u);
    EXPECT_NEAR(r.size_jump_median, 2.0f, 1e-3f);
    EXPECT_NEAR(r.size_jump_p90, 2.0f, 1e-3f);
    EXPECT_NEAR(r.size_spread, 2.0f, 1e-3f);
}

TEST(UvSeams, TheSpheresMeridianRunsOnAndItsPolesAreNotSeams) {
    SeamReport r = measure_uv_seams(make_sphere(), kF);
    EXPECT_EQ(r.seam_edges, 24u);  // one meridian, 24 rings
    EXPECT_GT(r.pole_edges, 0u);
    EXPECT_GT(r.continuous_fraction, 0.9f);
    EXPECT_LT(r.pattern_break, 0.15f);
}

TEST(UvSeams, ModelCommandReportsAndNamesABadFile) {
    std::ostringstream out, err;
    EXPECT_EQ(cli::run({"model", "teapot"}, out, err), 0) << err.str();
    EXPECT_NE(out.str().find("teapot: 6320 triangles"), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("pattern across seams: "), std::string::npos) << out.str();
    std::ostringstream out2, err2;
    EXPECT_EQ(cli::run({"model", "/nonexistent/dir/fox.obj"}, out2, err2), 1);
    EXPECT_NE(err2.str().find("fox.obj"), std::string::npos) << err2.str();
    std::ostringstream out3, err3;
    EXPECT_EQ(cli::run({"model"}, out3, err3), 2);
    std::ostringstream out4, err4;
    EXPECT_EQ(cli::run({"model", "teapot", "--set", "frequency=nope"}, out4, err4), 1);
}
