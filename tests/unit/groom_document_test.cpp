// groom_document_test.cpp: the editor's painted maps (groom/groom_document.hpp) and
// what the Groom mode stands on: a stroke painted point by point (StrokePainter) is
// the stroke applied at once; undo gives the maps back byte for byte and redo the
// painted ones, a map the stroke made is taken away again; the damage names the
// texels changed; the falloff; a ray picks the nearest face of a mesh; the history
// says which payload edits it undid and redid; the panel's settings are the strokes
// and fills they paint.
#include "geometry/mesh_pick.hpp"
#include "groom/groom_document.hpp"
#include "ui/edit_history.hpp"
#include "ui/groom_panel.hpp"

#include <glm/geometric.hpp>
#include "tests/groom_fixtures.hpp"

#include <gtest/gtest.h>

using namespace furlab;

namespace {
const Mesh& sphere() { return test::groom_sphere(); }
const TexelSurface& surface() { return test::sphere_surface(128); }
Stroke comb_stroke() {
    Stroke s;
    s.brush = Brush::comb;
    s.radius = 0.3f;
    s.strength = 0.8f;
    for (int i = 0; i <= 8; ++i) {
        const float a = -0.6f + 0.15f * static_cast<float>(i);
        s.points.push_back(glm::vec3(std::sin(a), 0.1f, std::cos(a)));
    }
    return s;
}
}  // namespace

TEST(GroomDocument, AStrokePaintedPointByPointIsTheStrokeAppliedAtOnce) {
    const Stroke s = comb_stroke();
    GroomMaps whole;
    whole.size = 128;
    apply_stroke(whole, surface(), s);
    GroomDocument doc;
    doc.reset(1, 128);
    doc.begin(s, {0});
    for (const glm::vec3& p : s.points) doc.add(surface(), p);
    ASSERT_TRUE(doc.painting());
    std::optional<GroomEdit> edit = doc.end(surface());
    ASSERT_TRUE(edit);
    EXPECT_EQ(doc.map(0, GroomMap::comb).rgba, whole.comb.rgba);
    EXPECT_EQ(edit->stroke.points.size(), s.points.size());
    ASSERT_EQ(doc.strokes().size(), 1u);
    EXPECT_TRUE(doc.dirty());
}

TEST(GroomDocument, UndoGivesTheMapsBackByteForByteAndRedoThePaintedOnes) {
    GroomDocument doc;
    doc.reset(2, 128);
    // A length map there before (as read from a file), then a length stroke on both coats.
    Image start;
    start.width = start.height = 128;
    start.rgba.assign(128 * 128 * 4, 200);
    doc.set_map(0, GroomMap::length, start);
    Stroke s = comb_stroke();
    s.brush = Brush::length;
    s.invert = true;
    doc.begin(s, {0, 1});
    for (const glm::vec3& p : s.points) doc.add(surface(), p);
    std::optional<GroomEdit> edit = doc.end(surface());
    ASSERT_TRUE(edit);
    ASSERT_EQ(edit->maps.size(), 2u);
    const Image painted0 = doc.map(0, GroomMap::length), painted1 = doc.map(1, GroomMap::length);
    EXPECT_NE(painted0.rgba, start.rgba);
    ASSERT_TRUE(doc.has(1, GroomMap::length));
    EXPECT_EQ(doc.strokes().back().coat, -1);  // every coat

    doc.apply(*edit, true);
    EXPECT_EQ(doc.map(0, GroomMap::length).rgba, start.rgba);
    EXPECT_FALSE(doc.has(1, GroomMap::length)) << "coat 1 had no map: the undo takes it away";
    EXPECT_TRUE(doc.strokes().empty());
    doc.apply(*edit, false);
    EXPECT_EQ(doc.map(0, GroomMap::length).rgba, painted0.rgba);
    EXPECT_EQ(doc.map(1, GroomMap::length).rgba, painted1.rgba);
    EXPECT_EQ(doc.strokes().size(), 1u);
    doc.mark_saved();
    EXPECT_FALSE(doc.dirty());
}

TEST(GroomDocument, TheDamageNamesTheTexelsChangedAndOnlyThose) {
    GroomDocument doc;
    doc.reset(1, 128);
    doc.take_damage();
    const uint64_t r0 = doc.revision();
    Stroke s = comb_stroke();
    s.points.resize(3);
    doc.begin(s, {0});
    for (const glm::vec3& p : s.points) doc.add(surface(), p);
    std::vector<MapDamage> d = doc.take_damage();
    ASSERT_EQ(d.size(), 1u);
    EXPECT_TRUE(d[0].whole) << "the map came into being";
    EXPECT_GT(doc.revision(), r0);
    doc.add(surface(), glm::vec3(0.3f, 0.1f, 0.95f));
    d = doc.take_damage();
    ASSERT_EQ(d.size(), 1u);
    EXPECT_FALSE(d[0].whole);
    std::optional<GroomEdit> edit = doc.end(surface());
    ASSERT_TRUE(edit);
    // Every texel that differs from neutral lies inside the edit's rectangle.
    const Image& m = doc.map(0, GroomMap::comb);
    const TexelRect& r = edit->maps[0].rect;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x)
            if (m.at(x, y)[0] != 128 || m.at(x, y)[1] != 128) {
                ASSERT_TRUE(x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1) << x << "," << y;
            }
}

TEST(GroomDocument, AFillIsOneStrokeToo) {
    GroomDocument doc;
    doc.reset(1, 128);
    Stroke f;
    f.is_fill = true;
    f.fill.kind = FillKind::height;
    f.fill.map = GroomMap::length;
    f.fill.low = 0.2f;
    doc.begin(f, {0});
    std::optional<GroomEdit> edit = doc.end(surface());
    ASSERT_TRUE(edit);
    EXPECT_TRUE(doc.has(0, GroomMap::length));
    doc.apply(*edit, true);
    EXPECT_FALSE(doc.has(0, GroomMap::length));
}

TEST(GroomBrush, TheFalloffFadesOverItsPartOfTheRadius) {
    EXPECT_FLOAT_EQ(dab_weight(0.5f, 1.0f, 0.8f, 0.0f), 0.8f);  // hard: full strength inside
    EXPECT_FLOAT_EQ(dab_weight(1.0f, 1.0f, 0.8f, 0.0f), 0.0f);
    EXPECT_FLOAT_EQ(dab_weight(0.4f, 1.0f, 1.0f, 0.5f), 1.0f);  // inside the inner half
    EXPECT_NEAR(dab_weight(0.75f, 1.0f, 1.0f, 0.5f), 0.5625f, 1e-6f);  // u = 0.5: (1 - 0.25)^2
    EXPECT_FLOAT_EQ(dab_weight(0.5f, 1.0f, 1.0f, 1.0f), dab_weight(0.5f, 1.0f, 1.0f));
}

TEST(MeshPick, ARayFindsTheNearestFaceAndItsNormalFacesTheRay) {
    std::optional<MeshHit> hit = pick_mesh(sphere(), glm::vec3(0.0f, 0.0f, 5.0f), glm::vec3(0.0f, 0.0f, -1.0f));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->position.z, 1.0f, 0.01f);
    EXPECT_NEAR(hit->distance, 4.0f, 0.01f);
    EXPECT_GT(hit->normal.z, 0.99f);
    EXPECT_FALSE(pick_mesh(sphere(), glm::vec3(0.0f, 3.0f, 5.0f), glm::vec3(0.0f, 0.0f, -1.0f)));
    // From inside, the far wall's inner face.
    hit = pick_mesh(sphere(), glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    ASSERT_TRUE(hit);
    EXPECT_LT(hit->normal.x, -0.99f);
}

TEST(EditHistory, PayloadEditsAreRecordedUnchangedAndToldWhenUndoneOrRedone) {
    EditHistory h;
    Look a = default_params(), b = a;
    b.coats[0].length = 0.5f;
    h.record(a, b);
    const uint64_t s = h.record_with_payload(b, b);  // the look unchanged: still a step
    EXPECT_EQ(h.size(), 2u);
    EXPECT_TRUE(h.holds(s));
    Look p = b;
    ASSERT_TRUE(h.undo(p));
    ASSERT_TRUE(h.undo(p));
    ASSERT_TRUE(h.redo(p));
    const std::vector<EditHistory::Step> steps = h.take_steps();
    ASSERT_EQ(steps.size(), 1u) << "only the payload edit is told";
    EXPECT_EQ(steps[0].serial, s);
    EXPECT_TRUE(steps[0].undo);
    EXPECT_TRUE(h.take_steps().empty());
    h.record(a, b);  // a new branch drops the undone payload edit
    EXPECT_FALSE(h.holds(s));
}

// Found by scripts/fuzz-strokes: a stroke to a point 8 away from the model took
// seconds a dab (its snap searched millions of empty cells).
TEST(GroomSurface, APointFarFromTheModelSnapsToItsNearestPoint) {
    const glm::vec3 far = surface().nearest_point(glm::vec3(0.0f, 0.0f, 50.0f));
    EXPECT_NEAR(far.z, 1.0f, 0.05f);
    EXPECT_NEAR(glm::length(far), 1.0f, 0.02f);
    std::vector<Stroke> strokes;
    std::string error;
    ASSERT_TRUE(parse_strokes(R"([{"brush": "comb", "radius": 0.3, "points": [[-0.4, 0.2, 0.9], [0.4, 0.2, 8.9]]}])",
                              "far.json", strokes, error))
        << error;
    GroomMaps maps;
    maps.size = 128;
    EXPECT_FALSE(apply_stroke(maps, surface(), strokes[0]).empty());
}

// The panel's settings as the strokes they paint: Ctrl inverts only what it shrinks or
// removes, and a distance fill is from the point picked, out to its reach.
TEST(GroomPanel, TheSettingsAreTheStrokesAndFillsTheyPaint) {
    GroomPanelState s;
    s.brush = Brush::density;
    s.radius = 0.2f;
    s.falloff = 0.3f;
    Stroke st = stroke_settings(s, true);
    EXPECT_TRUE(st.invert);
    EXPECT_FLOAT_EQ(st.radius, 0.2f);
    EXPECT_FLOAT_EQ(st.falloff, 0.3f);
    s.brush = Brush::comb;
    EXPECT_FALSE(stroke_settings(s, true).invert) << "Ctrl does not invert a comb";
    s.fill = FillKind::distance;
    s.fill_from = glm::vec3(0.0f, 1.0f, 0.0f);
    s.fill_reach = 0.7f;
    s.fill_low = 0.2f;
    s.fill_high = 1.0f;
    const Stroke f = fill_settings(s);
    ASSERT_TRUE(f.is_fill);
    EXPECT_EQ(f.fill.kind, FillKind::distance);
    EXPECT_EQ(f.fill.from, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_FLOAT_EQ(f.fill.radius, 0.7f);
    // Filled from the north pole: short there, as low says, long far from it.
    GroomDocument doc;
    doc.reset(1, 128);
    doc.begin(f, {0});
    ASSERT_TRUE(doc.end(surface()));
    const Image& len = doc.map(0, GroomMap::length);
    int nx = 0, ny = 0;
    float nearest = 1e9f;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x)
            if (surface().covered(x, y)) {
                const float d = glm::length(surface().at(x, y).position - f.fill.from);
                if (d < nearest) {
                    nearest = d;
                    nx = x;
                    ny = y;
                }
            }
    EXPECT_LT(len.at(nx, ny)[0], 80) << "at the point: low, 0.2";
    EXPECT_EQ(len.at(64, 64)[0], 255) << "on the equator, past the reach: high, 1";
}

// A coat added keeps the strokes unsaved; an edit of maps of another size is no edit.
TEST(GroomDocument, ACoatAddedKeepsTheStrokesAndAnEditOfAnotherSizeIsNone) {
    GroomDocument doc;
    doc.reset(1, 128);
    Stroke s = comb_stroke();
    doc.begin(s, {0});
    for (const glm::vec3& p : s.points) doc.add(surface(), p);
    std::optional<GroomEdit> edit = doc.end(surface());
    ASSERT_TRUE(edit);
    const uint64_t before = doc.hash();
    doc.resize_coats(2);
    EXPECT_TRUE(doc.dirty()) << "adding a coat saved the strokes";
    EXPECT_EQ(doc.coats(), 2);
    EXPECT_EQ(doc.strokes().size(), 1u);
    EXPECT_TRUE(doc.has(0, GroomMap::comb));
    doc.resize_coats(1);
    EXPECT_EQ(doc.hash(), before);
    GroomDocument small;
    small.reset(1, 32);
    small.apply(*edit, false);  // its rectangle lies past a 32 map: nothing, and no fault
    EXPECT_FALSE(small.has(0, GroomMap::comb));
}
