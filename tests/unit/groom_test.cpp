// groom_test.cpp: the brush engine (groom/): every texel of the sphere's map has its
// surface point, none twice; a dab paints only within its reach and by the falloff;
// a comb stroke across the sphere's UV seam (s = 0 | 1) gives one direction on the
// model on both sides, and across a generated seam between a UV island and a mirrored
// one; mirror_x paints the mirror image; cut, puff, smooth and erase do
// what they say; the height, distance and facing fills fill; strokes files are read
// with their errors named by JSON path, and
// written back the same.
#include "groom/strokes.hpp"

#include <glm/geometric.hpp>
#include "tests/groom_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace furlab;

namespace {
const Mesh& sphere() { return test::groom_sphere(); }
const TexelSurface& surface() { return test::sphere_surface(256); }
GroomMaps fresh() {
    GroomMaps m;
    m.size = 256;
    return m;
}
// A comb texel's direction on the model.
glm::vec3 combed(const GroomMaps& m, int x, int y) {
    const uint8_t* t = m.comb.at(x, y);
    const TexelPoint& p = surface().at(x, y);
    return (t[0] - 128.0f) / 127.0f * p.tangent + (t[1] - 128.0f) / 127.0f * p.bitangent;
}
}  // namespace

TEST(Groom, EverySphereTexelHasOnePointOnTheSurface) {
    const TexelSurface& s = surface();
    EXPECT_EQ(s.overlapping(), 0);
    // All but part of the rows next to the poles: there half of each UV quad would be a
    // triangle with two corners at the pole, of no area on the model, and no texel
    // under it lies on the surface.
    EXPECT_GT(s.covered_count(), 256 * 256 * 95 / 100);
    for (int y = 16; y < 240; ++y)
        for (int x = 0; x < 256; ++x) ASSERT_TRUE(s.covered(x, y)) << x << "," << y;
    for (int y = 0; y < 256; y += 17)
        for (int x = 0; x < 256; x += 13) {
            if (!s.covered(x, y)) continue;
            const TexelPoint& p = s.at(x, y);
            EXPECT_NEAR(glm::length(p.position), 1.0f, 0.01f);
            EXPECT_NEAR(glm::dot(p.tangent, p.normal), 0.0f, 1e-4f);
        }
    // Row 0 is t = 1, as the shaders read a map's top row.
    const glm::vec3 top = s.at(128, 20).position, bottom = s.at(128, 235).position;
    const Vertex& v0 = sphere().vertices.front();
    EXPECT_NE(top.y > 0, bottom.y > 0);
    EXPECT_EQ(top.y > 0, (v0.uv.y > 0.5f) == (v0.position.y > 0)) << "t's direction as the mesh has it";
}

TEST(Groom, ADabPaintsWithinItsReachOnly) {
    GroomMaps m = fresh();
    Dab d;
    d.brush = Brush::length;
    d.center = glm::vec3(0.0f, 0.0f, 1.0f);
    d.radius = 0.2f;
    d.invert = true;
    const TexelRect r = apply_dab(m, surface(), d);
    ASSERT_FALSE(r.empty());
    int inside = 0, outside_changed = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            if (!surface().covered(x, y)) continue;
            const float dist = glm::length(surface().at(x, y).position - d.center);
            const uint8_t v = m.length.at(x, y)[0];
            if (dist < 0.1f) inside += v < 255;
            if (dist >= 0.2f) outside_changed += v != 255;
            if (v != 255) {
                EXPECT_TRUE(x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1) << "outside the rectangle said";
            }
        }
    EXPECT_GT(inside, 0);
    EXPECT_EQ(outside_changed, 0);
    EXPECT_FLOAT_EQ(dab_weight(0.0f, 0.2f, 1.0f), 1.0f);
    EXPECT_FLOAT_EQ(dab_weight(0.2f, 0.2f, 1.0f), 0.0f);
    EXPECT_GT(dab_weight(0.05f, 0.2f, 1.0f), dab_weight(0.15f, 0.2f, 1.0f));
}

TEST(Groom, ACombAcrossTheSeamIsOneDirectionOnBothSides) {
    // The sphere's s wraps where its first vertex column meets its last.
    const Vertex& v0 = sphere().vertices.front();
    (void)v0;
    glm::vec3 seam(0.0f);
    for (const Vertex& v : sphere().vertices)
        if (v.uv.x == 0.0f && std::abs(v.position.y) < 0.2f) seam = v.position;
    ASSERT_NE(seam, glm::vec3(0.0f));
    GroomMaps m = fresh();
    Stroke s;
    s.brush = Brush::comb;
    s.radius = 0.25f;
    const glm::vec3 across = glm::normalize(glm::cross(glm::vec3(0, 1, 0), seam));
    s.points = {seam - 0.3f * across, seam + 0.3f * across};
    apply_stroke(m, surface(), s);
    // Texels on both sides of s = 0 near the seam point: their directions on the model agree.
    int sides[2] = {0, 0};
    for (int y = 0; y < 256; ++y)
        for (int x : {1, 254}) {
            if (!surface().covered(x, y) || glm::length(surface().at(x, y).position - seam) > 0.1f) continue;
            const glm::vec3 dir = combed(m, x, y);
            ASSERT_GT(glm::length(dir), 0.5f) << "texel " << x << "," << y << " not combed";
            EXPECT_GT(glm::dot(glm::normalize(dir), across), 0.95f) << "texel " << x << "," << y;
            ++sides[x == 1 ? 0 : 1];
        }
    EXPECT_GT(sides[0], 0);
    EXPECT_GT(sides[1], 0);
}

TEST(Groom, MirrorCutPuffSmoothAndErase) {
    GroomMaps m = fresh();
    Stroke cut;
    cut.brush = Brush::cut;
    cut.radius = 0.15f;
    cut.value = 0.25f;
    cut.mirror_x = true;
    cut.points = {glm::vec3(0.6f, 0.0f, 0.8f)};
    apply_stroke(m, surface(), cut);
    int right = 255, left = 255;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            const glm::vec3 p = surface().at(x, y).position;
            if (glm::length(p - glm::vec3(0.6f, 0.0f, 0.8f)) < 0.02f) right = std::min<int>(right, m.length.at(x, y)[0]);
            if (glm::length(p - glm::vec3(-0.6f, 0.0f, 0.8f)) < 0.02f) left = std::min<int>(left, m.length.at(x, y)[0]);
        }
    EXPECT_NEAR(right, 64, 3) << "cut to a quarter";
    EXPECT_EQ(left, right) << "mirror_x cuts the mirror image alike";

    Stroke comb;
    comb.brush = Brush::comb;
    comb.radius = 0.2f;
    comb.points = {glm::vec3(-0.2f, 0.0f, 1.0f), glm::vec3(0.2f, 0.0f, 1.0f)};
    apply_stroke(m, surface(), comb);
    Stroke puff = comb;
    puff.brush = Brush::puff;
    apply_stroke(m, surface(), puff);
    Stroke erase = comb;
    erase.brush = Brush::erase;
    erase.map = GroomMap::length;
    erase.points = {glm::vec3(0.6f, 0.0f, 0.8f), glm::vec3(-0.6f, 0.0f, 0.8f)};
    erase.radius = 0.3f;
    apply_stroke(m, surface(), erase);
    double flow = 0, length_left = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            if (glm::length(surface().at(x, y).position - glm::vec3(0, 0, 1)) < 0.05f)
                flow = std::max<double>(flow, glm::length(combed(m, x, y)));
            if (glm::length(surface().at(x, y).position - glm::vec3(0.6f, 0.0f, 0.8f)) < 0.02f)
                length_left = std::max<double>(length_left, 255 - m.length.at(x, y)[0]);
        }
    EXPECT_LT(flow, 0.3) << "puff turns the strands back up";
    EXPECT_LT(length_left, 40) << "erase brings the length back";
    // Smooth evens a hard edge out.
    GroomMaps s = fresh();
    ensure_map(s, GroomMap::density);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 128; ++x) s.density.at(x, y)[0] = s.density.at(x, y)[1] = s.density.at(x, y)[2] = 0;
    Dab smooth;
    smooth.brush = Brush::smooth;
    smooth.active = GroomMap::density;
    smooth.center = surface().at(128, 128).position;
    smooth.radius = 0.2f;
    apply_dab(s, surface(), smooth);
    EXPECT_GT(s.density.at(128, 128)[0], 0);
    EXPECT_LT(s.density.at(128, 128)[0], 255);
}

TEST(Groom, StrokesFilesSayWhatIsWrongByPath) {
    std::vector<Stroke> out;
    std::string error;
    EXPECT_FALSE(parse_strokes("{}", "s.json", out, error));
    EXPECT_EQ(error, "s.json: /: expected an array of strokes");
    EXPECT_FALSE(parse_strokes(R"([{"brush": "rake", "points": [[0,0,1]]}])", "s.json", out, error));
    EXPECT_EQ(error, "s.json: /0/brush: expected one of comb, length, cut, density, color, puff, smooth, erase");
    EXPECT_FALSE(parse_strokes(R"([{"brush": "comb", "points": [[0,0,1]]}, {"brush": "cut", "radius": -1, "points": [[0,0,1]]}])",
                               "s.json", out, error));
    EXPECT_EQ(error, "s.json: /1/radius: expected a number in (0, 2] (model units; the model's radius is 1)");
    EXPECT_FALSE(parse_strokes(R"([{"brush": "comb", "points": [[0,0,"x"]]}])", "s.json", out, error));
    EXPECT_EQ(error, "s.json: /0/points/0: expected [x, y, z], finite, within 100 of the model");
    EXPECT_FALSE(parse_strokes(R"([{"brush": "comb", "points": [[0,0,1]], "colour": [1,0,0]}])", "s.json", out, error));
    EXPECT_EQ(error, "s.json: /0/colour: not a stroke's key");
    EXPECT_FALSE(parse_strokes("[1,\n 2", "s.json", out, error));
    EXPECT_EQ(error.rfind("s.json: not JSON: parse error at line 2, column 3", 0), 0u) << error;
    EXPECT_FALSE(parse_strokes("[1e400]", "s.json", out, error));  // past a double's range
    EXPECT_EQ(error.rfind("s.json: not JSON: ", 0), 0u) << error;
    // Past a float's range (found by fuzz-strokes: it read as inf and wrote back as null).
    EXPECT_FALSE(parse_strokes(R"([{"fill": "distance", "from": [0, 1, 1e39]}])", "s.json", out, error));
    EXPECT_EQ(error, "s.json: /0/from: expected [x, y, z]");
    EXPECT_FALSE(parse_strokes(R"([{"brush": "comb", "points": [[0, 0, 1]], "radius": 1e300}])", "s.json", out, error));
    EXPECT_EQ(error, "s.json: /0/radius: expected a number in (0, 2] (model units; the model's radius is 1)");
    EXPECT_FALSE(parse_strokes(R"([{"fill": "height", "coat": 4294967297}])", "s.json", out, error));
    EXPECT_EQ(error, "s.json: /0/coat: expected a coat's index, 0..3");
    const std::string text = R"([{"brush": "color", "radius": 0.1, "strength": 0.5, "points": [[0,0,1],[0,0.1,1]],
                                  "color": [1, 0, 0], "mirror_x": true, "coat": 1}])";
    ASSERT_TRUE(parse_strokes(text, "s.json", out, error)) << error;
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].brush, Brush::color);
    EXPECT_EQ(out[0].coat, 1);
    EXPECT_TRUE(out[0].mirror_x);
    std::vector<Stroke> again;
    ASSERT_TRUE(parse_strokes(strokes_to_json(out), "copy", again, error)) << error;
    EXPECT_EQ(strokes_to_json(again), strokes_to_json(out)) << "what the editor copies reads back the same";
}

TEST(Groom, FillsFromTheSurface) {
    auto value_near = [](const GroomMaps& m, GroomMap which, glm::vec3 at) {
        int best = -1;
        float nearest = 1e9f;
        for (int y = 0; y < 256; ++y)
            for (int x = 0; x < 256; ++x) {
                if (!surface().covered(x, y)) continue;
                const float d = glm::length(surface().at(x, y).position - at);
                if (d < nearest) nearest = d, best = m.of(which).at(x, y)[0];
            }
        return best;
    };
    GroomMaps m = fresh();
    Stroke height;
    height.is_fill = true;
    height.fill = Fill{FillKind::height, GroomMap::length, 0.2f, 1.0f};
    apply_stroke(m, surface(), height);
    EXPECT_NEAR(value_near(m, GroomMap::length, glm::vec3(0, 1, 0)), 255, 4);
    EXPECT_NEAR(value_near(m, GroomMap::length, glm::vec3(0, -1, 0)), 51, 4);
    EXPECT_NEAR(value_near(m, GroomMap::length, glm::vec3(1, 0, 0)), 153, 4) << "the middle: halfway";
    Stroke dist;
    dist.is_fill = true;
    dist.fill = Fill{FillKind::distance, GroomMap::density, 0.0f, 1.0f, 1.0f, glm::vec3(0, 0, 1), 0.5f};
    apply_stroke(m, surface(), dist);
    EXPECT_LT(value_near(m, GroomMap::density, glm::vec3(0, 0, 1)), 10) << "bare at the point";
    EXPECT_NEAR(value_near(m, GroomMap::density, glm::vec3(0.2425f, 0, 0.9701f)), 128, 12) << "halfway at 0.25";
    EXPECT_EQ(value_near(m, GroomMap::density, glm::vec3(0, 0, -1)), 255) << "full past the radius";
    Stroke down;
    down.is_fill = true;
    down.fill = Fill{FillKind::facing_down, GroomMap::color, 1.0f, 0.0f, 0.5f};
    apply_stroke(m, surface(), down);
    EXPECT_EQ(value_near(m, GroomMap::color, glm::vec3(0, 1, 0)), 255) << "facing up keeps white";
    EXPECT_NEAR(value_near(m, GroomMap::color, glm::vec3(0, -1, 0)), 128, 3) << "half strength towards black";

    std::vector<Stroke> out;
    std::string error;
    ASSERT_TRUE(parse_strokes(R"([{"fill": "curvature", "map": "length", "low": 1, "high": 0.4, "coat": 1}])", "f.json",
                              out, error)) << error;
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out[0].is_fill);
    EXPECT_EQ(out[0].coat, 1);
    EXPECT_EQ(out[0].target(), GroomMap::length);
    std::vector<Stroke> again;
    ASSERT_TRUE(parse_strokes(strokes_to_json(out), "copy", again, error)) << error;
    EXPECT_EQ(strokes_to_json(again), strokes_to_json(out));
    EXPECT_FALSE(parse_strokes(R"([{"fill": "curvature", "map": "comb"}])", "f.json", out, error));
    EXPECT_EQ(error, "f.json: /0/map: expected one of length, density, color (a comb is not filled)");
    EXPECT_FALSE(parse_strokes(R"([{"fill": "distance"}])", "f.json", out, error));
    EXPECT_EQ(error, "f.json: /0/from: a distance fill needs its point [x, y, z]");
    EXPECT_FALSE(parse_strokes(R"([{"fill": "slope"}])", "f.json", out, error));
    EXPECT_EQ(error, "f.json: /0/fill: expected one of height, facing_up, facing_down, curvature, distance");
}

// A generated mesh with a real seam: a strip of the plane z = 0, its two halves two UV
// islands far apart in the map, the right one mirrored (s runs against x there). A comb
// stroke across the seam paints both islands, each texel's flow in its own frame, so on
// the model both sides lie the stroke's way.
TEST(Groom, ACombAcrossAMirroredSeamPaintsBothIslandsOneWay) {
    Mesh strip;
    auto vertex = [&](float x, float y, float s, float t, float sign) {
        strip.vertices.push_back({glm::vec3(x, y, 0.0f), glm::vec3(0, 0, 1), glm::vec4(sign, 0, 0, sign), glm::vec2(s, t)});
        return static_cast<uint32_t>(strip.vertices.size() - 1);
    };
    const int n = 16;
    for (int side = 0; side < 2; ++side)
        for (int i = 0; i < n; ++i) {
            // Left: x -1..0 to s 0.05..0.40; right: x 0..1 to s 0.95..0.60 (mirrored).
            const float x0 = side == 0 ? -1.0f + i / float(n) : i / float(n), x1 = x0 + 1.0f / n;
            auto s_of = [&](float x) { return side == 0 ? 0.05f + (x + 1.0f) * 0.35f : 0.95f - x * 0.35f; };
            const float sign = side == 0 ? 1.0f : -1.0f;
            const uint32_t a = vertex(x0, -0.5f, s_of(x0), 0.3f, sign), b = vertex(x1, -0.5f, s_of(x1), 0.3f, sign),
                           c = vertex(x1, 0.5f, s_of(x1), 0.7f, sign), d = vertex(x0, 0.5f, s_of(x0), 0.7f, sign);
            // Counter-clockwise seen from +z, in 3D (the mirrored island's UVs run clockwise).
            for (uint32_t k : {a, b, c, a, c, d}) strip.indices.push_back(k);
        }
    const TexelSurface texels(strip, 256);
    EXPECT_EQ(texels.overlapping(), 0);
    GroomMaps m;
    m.size = 256;
    Stroke s;
    s.brush = Brush::comb;
    s.radius = 0.3f;
    s.points = {glm::vec3(-0.4f, 0.0f, 0.0f), glm::vec3(0.4f, 0.0f, 0.0f)};
    apply_stroke(m, texels, s);
    int left = 0, right = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            if (!texels.covered(x, y)) continue;
            const TexelPoint& p = texels.at(x, y);
            if (std::abs(p.position.x) > 0.1f || std::abs(p.position.y) > 0.1f) continue;
            const uint8_t* t = m.comb.at(x, y);
            const glm::vec3 dir = (t[0] - 128.0f) / 127.0f * p.tangent + (t[1] - 128.0f) / 127.0f * p.bitangent;
            EXPECT_GT(dir.x, 0.9f) << "texel " << x << "," << y << " at x " << p.position.x;
            (p.position.x < 0 ? left : right) += 1;
            if (p.position.x > 0) {
                EXPECT_LT(t[0], 128) << "the mirrored island's +s runs against x";
            }
        }
    EXPECT_GT(left, 10);
    EXPECT_GT(right, 10);
}
