// strand_length_test.cpp: no strand of the `strands` pattern ends past `length`,
// whatever its length variation, curl and clumping: each strand's path through the
// coat (its centre at height h, tests/strand_reference.hpp, in model units: cells of
// pi / cells_t, heights of h * length) is integrated up to the top it reaches and
// must be no longer than `length`. Also the grid's counts against the seed's density.
#include "tests/strand_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace furlab;

namespace {

// Arc length of the strand of cell (cx, cy) from its root to its top, model units.
double path_length(const Look& p, int cx, int cy) {
    const StrandGrid g = strand_grid(p);
    const double cell = kModelUnitsPerTextureUnit / g.cells_t;
    test::RefStrand s = test::ref_strand(p, cx, cy, 0.0f);
    constexpr int kSteps = 4000;
    double sum = 0;
    glm::vec2 prev = test::ref_offset(p, s, 0.0f);
    for (int i = 1; i <= kSteps; ++i) {
        float h = s.top * static_cast<float>(i) / kSteps;
        glm::vec2 c = test::ref_offset(p, s, h);
        double dx = (c.x - prev.x) * cell, dy = (c.y - prev.y) * cell, dz = p.coats[0].length * s.top / kSteps;
        sum += std::sqrt(dx * dx + dy * dy + dz * dz);
        prev = c;
    }
    return sum;
}

}  // namespace

TEST(StrandLength, NeverPastLengthWhateverVariationCurlAndClumping) {
    Look p;
    p.coats[0].pattern = Pattern::strands;
    int checked = 0;
    for (float length : {0.02f, 0.12f, 0.5f})
        for (float frequency : {10.0f, 250.0f, 2000.0f})
            for (float curl : {0.0f, 1.0f, 4.0f})
                for (float clumping : {0.0f, 1.0f})
                    for (float variation : {0.0f, 0.5f, 1.0f}) {
                        p.coats[0].length = length;
                        p.coats[0].frequency = frequency;
                        p.coats[0].curl = curl;
                        p.coats[0].curl_radius = 0.25f;
                        p.coats[0].clumping = clumping;
                        p.coats[0].clump_size = 2.0f;
                        p.coats[0].length_variation = variation;
                        double longest = 0;
                        for (int i = 0; i < 12; ++i) {
                            test::RefStrand s = test::ref_strand(p, 3 * i, 7 * i + 1, 0.0f);
                            EXPECT_LE(s.top, 1.0f);
                            longest = std::max(longest, path_length(p, 3 * i, 7 * i + 1));
                            ++checked;
                        }
                        EXPECT_LE(longest, length * (1.0 + 1e-4))
                            << "length " << length << " f " << frequency << " curl " << curl << " clumping "
                            << clumping << " variation " << variation;
                        // Straight strands of full length reach the outermost shell.
                        if (curl == 0.0f && clumping == 0.0f && variation == 0.0f) {
                            EXPECT_NEAR(longest, length, 1e-4 * length);
                        }
                    }
    EXPECT_GT(checked, 1000);
}

TEST(StrandLength, GridHasTheSeedsDensityAndWraps) {
    Look p;
    for (float f : {10.0f, 250.0f, 1000.0f}) {
        p.coats[0].frequency = f;
        StrandGrid g = strand_grid(p);
        EXPECT_EQ(g.cells_s, std::round(g.cells_s)) << "whole along s, so the grid closes";
        // The seed's function has two strands per period cell (pi/f by 2 pi/f): f^2/pi^2 a unit.
        double seed = f * f / (std::numbers::pi * std::numbers::pi);
        EXPECT_NEAR(g.cells_s * g.cells_t / seed, 1.0, 0.15) << f;
    }
}

// The 2x2 search (FURLAB_STRAND_NEAR4) holds only while no strand's disc reaches
// further than cell_reach from its cell's centre along either axis: checked on the
// reference's strands over their heights, at the default look (which must take the
// 2x2) and at the widest settings (which must not).
TEST(StrandLength, CellReachBoundsEveryDisc) {
    Look wide;
    wide.coats[0].pattern = Pattern::strands;
    wide.coats[0].strand_jitter = 1.0f;
    wide.coats[0].thickness = 0.35f;
    wide.coats[0].taper = 0.3f;
    wide.coats[0].clumping = 1.0f;
    wide.coats[0].clump_size = 3.0f;
    wide.coats[0].curl = 2.0f;
    wide.coats[0].curl_radius = 0.25f;
    Look def;
    def.coats[0].pattern = Pattern::strands;
    EXPECT_TRUE(strand_grid(def).near4) << strand_grid(def).cell_reach;
    EXPECT_FALSE(strand_grid(wide).near4);
    for (const Look& p : {def, wide}) {
        const float bound = strand_grid(p).cell_reach;
        float widest = 0.0f;
        for (int cy = 0; cy < 40; ++cy)
            for (int cx = 0; cx < 40; ++cx) {
                test::RefStrand s = test::ref_strand(p, cx, cy, 0.0f);
                for (int i = 0; i <= 32; ++i) {
                    float h = s.top * static_cast<float>(i) / 32.0f;
                    glm::vec2 d = test::ref_centre(p, s, h) - glm::vec2(cx + 0.5f, cy + 0.5f);
                    float r = test::ref_radius(p, s, h);
                    widest = std::max(widest, std::max(std::abs(d.x), std::abs(d.y)) + r);
                }
            }
        EXPECT_LE(widest, bound + 1e-5f);
        EXPECT_GT(widest, 0.7f * bound) << "the bound is not loose";
    }
}
