// uv_layout_test.cpp: the UV layout picture (renderer/uv_layout.hpp): a face lands
// where the maps read it (t = 0 at the bottom), outlined and faintly filled, on a
// transparent background; faces of a tiling texture are moved to the unit square;
// a broken UV draws nothing rather than hanging; the sphere's layout covers the
// square. And the size follows the map.
#include "renderer/uv_layout.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace furlab;

namespace {

// One triangle with these UVs (its positions do not matter to the layout).
Mesh face(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    Mesh m;
    for (glm::vec2 uv : {a, b, c}) {
        Vertex v{};
        v.uv = uv;
        m.vertices.push_back(v);
    }
    m.indices = {0, 1, 2};
    return m;
}

int alpha(const Image& img, int x, int y) { return img.at(x, y)[3]; }

}  // namespace

TEST(UvLayout, AFaceLandsWhereTheMapsReadIt) {
    // The lower left quarter of the texture: (s, t) in 0..0.5, t = 0 the bottom row.
    const Image img = uv_layout_image(face({0.05f, 0.05f}, {0.45f, 0.05f}, {0.05f, 0.45f}), 100, 100);
    ASSERT_EQ(img.width, 100);
    ASSERT_EQ(img.height, 100);
    EXPECT_GT(alpha(img, 15, 85), 0) << "inside the face: filled";
    EXPECT_LT(alpha(img, 15, 85), 128) << "faintly: the paint under it shows";
    EXPECT_EQ(alpha(img, 15, 15), 0) << "the upper left is t near 1: empty";
    EXPECT_EQ(alpha(img, 85, 85), 0);
    // Its bottom edge (t = 0.05) is an opaque line in row 95.
    EXPECT_EQ(alpha(img, 25, 95), 255);
}

TEST(UvLayout, ATilingFaceIsMovedToTheSquareAndABrokenOneDrawsNothing) {
    // Binary fractions, so that the whole tiles come off exactly.
    const Image tiled = uv_layout_image(face({2.0625f, -0.9375f}, {2.4375f, -0.9375f}, {2.0625f, -0.5625f}), 64, 64);
    const Image plain = uv_layout_image(face({0.0625f, 0.0625f}, {0.4375f, 0.0625f}, {0.0625f, 0.4375f}), 64, 64);
    EXPECT_GT(alpha(plain, 10, 50), 0);
    EXPECT_EQ(tiled.rgba, plain.rgba);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Image broken = uv_layout_image(face({nan, 0}, {0.5f, 0}, {0, 0.5f}), 64, 64);
    for (size_t i = 3; i < broken.rgba.size(); i += 4) ASSERT_EQ(broken.rgba[i], 0);
    // A face a million tiles wide: drawn within the picture's bounds, and at once.
    const Image huge = uv_layout_image(face({0, 0}, {1e6f, 0}, {0, 1e6f}), 64, 64);
    EXPECT_EQ(huge.width, 64);
}

TEST(UvLayout, TheSpheresLayoutCoversTheSquare) {
    const Image img = uv_layout_image(make_sphere(), 1024, 512);
    size_t covered = 0, lines = 0;
    for (size_t i = 3; i < img.rgba.size(); i += 4) {
        covered += img.rgba[i] > 0;
        lines += img.rgba[i] == 255;
    }
    const size_t n = img.rgba.size() / 4;
    EXPECT_GT(covered, n * 96 / 100) << "(the rows at the poles are fans, partly empty)";
    EXPECT_GT(lines, n / 20) << "the faces are outlined";
    EXPECT_LT(lines, n / 4);
}

TEST(UvLayout, TheSizeIsTheMapsOrADefault) {
    int w = 0, h = 0;
    uv_layout_size(1024, 512, w, h);
    EXPECT_EQ(w, 1024);
    EXPECT_EQ(h, 512);
    uv_layout_size(0, 0, w, h);
    EXPECT_EQ(w, 2048);
    EXPECT_EQ(h, 2048);
}
