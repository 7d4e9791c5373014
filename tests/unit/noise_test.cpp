// noise_test.cpp: the CPU Perlin noise: deterministic for a seed, tileable, sized by
// the seed's rule, and equal to the point function the shader version mirrors.
#include "geometry/noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace furlab;

TEST(Noise, DeterministicPerSeed) {
    NoiseImage a = make_noise(64, 7), b = make_noise(64, 7), c = make_noise(64, 8);
    EXPECT_EQ(a.rgb, b.rgb);
    EXPECT_NE(a.rgb, c.rgb);
}

TEST(Noise, ChannelsAreIndependentAndBounded) {
    NoiseImage n = make_noise(128, 3);
    double corr = 0, var0 = 0, var1 = 0, lo = 1e9, hi = -1e9;
    for (size_t i = 0; i < n.rgb.size() / 3; ++i) {
        float r = n.rgb[3 * i], g = n.rgb[3 * i + 1];
        corr += r * g;
        var0 += r * r;
        var1 += g * g;
        for (int c = 0; c < 3; ++c) {
            lo = std::min<double>(lo, n.rgb[3 * i + c]);
            hi = std::max<double>(hi, n.rgb[3 * i + c]);
        }
    }
    EXPECT_LT(std::abs(corr / std::sqrt(var0 * var1)), 0.2);
    EXPECT_GT(hi, 0.3);
    EXPECT_LT(lo, -0.3);
    EXPECT_LE(hi, 1.3);
    EXPECT_GE(lo, -1.3);
}

TEST(Noise, TilesSeamlessly) {
    // The jump across the wrap (last column to first) is no larger than between any
    // two neighbouring columns.
    NoiseImage n = make_noise(256, 11);
    auto at = [&](int x, int y, int c) { return n.rgb[(static_cast<size_t>(y) * n.size + x) * 3 + c]; };
    double wrap = 0, inside = 0;
    for (int y = 0; y < n.size; ++y)
        for (int c = 0; c < 3; ++c) {
            wrap = std::max<double>(wrap, std::abs(at(n.size - 1, y, c) - at(0, y, c)));
            wrap = std::max<double>(wrap, std::abs(at(y, n.size - 1, c) - at(y, 0, c)));
            for (int x = 0; x + 1 < n.size; ++x) inside = std::max<double>(inside, std::abs(at(x + 1, y, c) - at(x, y, c)));
        }
    EXPECT_LE(wrap, inside * 1.05);
    EXPECT_GT(inside, 0.0);
}

TEST(Noise, TextureMatchesPointFunction) {
    NoiseImage n = make_noise(128, 5);
    for (int y : {0, 17, 64, 127})
        for (int x : {0, 33, 100, 127}) {
            float u = (x + 0.5f) / n.size, v = (y + 0.5f) / n.size;
            float expected = 0.8f * perlin(u * n.cells, v * n.cells, n.cells, 5, 0) +
                             0.4f * perlin(u * 2 * n.cells, v * 2 * n.cells, 2 * n.cells, 5, 3);
            EXPECT_NEAR(n.rgb[(static_cast<size_t>(y) * n.size + x) * 3], expected, 1e-4f) << x << "," << y;
        }
}

TEST(Noise, SizeFollowsFrequency) {
    EXPECT_EQ(auto_noise_size(250), 512);
    EXPECT_EQ(auto_noise_size(10), 32);
    EXPECT_EQ(auto_noise_size(1), 16);
    EXPECT_EQ(auto_noise_size(2000), 2048);
    int previous = 0;
    for (float f = 10; f <= 2000; f *= 1.3f) {
        EXPECT_GE(auto_noise_size(f), previous);  // larger for higher frequencies
        previous = auto_noise_size(f);
    }
    EXPECT_EQ(make_noise(5, 1).size, 16);      // clamped to 16..2048
    EXPECT_EQ(noise_cells(512), 32);
}
