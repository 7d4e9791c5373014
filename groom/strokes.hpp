// strokes.hpp: grooming strokes as data: what `furlab groom --strokes S.json` applies
// and the editor records, so a groom replays on a new version of a model. A strokes
// file is a JSON array of strokes, each
//   {"brush": "comb", "radius": 0.15, "strength": 1.0, "points": [[x, y, z], ...]}
// with optional "mirror_x", "falloff" (0..1), "color" [r, g, b], "value" (cut), "coat" (one coat's
// maps; all coats' without it), "invert" (shrink, remove) and "map" (what smooth and
// erase act on). Points are in the model's normalised space (radius 1) and snap to the
// nearest surface point; a stroke is dabs a quarter of its radius apart along them.
// An entry {"fill": "height" | "facing_up" | "facing_down" | "curvature" | "distance",
// "map": "length", "low": 0.3, "high": 1.0} fills a map from the surface instead
// (fill.hpp; "from" [x, y, z] and "radius" for distance; "strength", "coat").
// GL-free; not here: the maps' files (app/cli/cmd_groom.cpp).
#pragma once

#include "groom/brush.hpp"
#include "groom/fill.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace furlab {

struct Stroke {
    Brush brush = Brush::comb;
    float radius = 0.15f;
    float strength = 1.0f;
    float falloff = 1.0f;  // Dab::falloff
    std::vector<glm::vec3> points;
    bool mirror_x = false;
    glm::vec3 color{1.0f};
    float value = 0.5f;
    int coat = -1;  // -1: every coat
    bool invert = false;
    GroomMap map = GroomMap::comb;
    bool is_fill = false;  // a fill from the surface, `fill`, not a path of dabs
    Fill fill;
    // The map it paints: the brush's, or the fill's.
    GroomMap target() const { return is_fill ? fill.map : map_of(brush, map); }
};

constexpr size_t kStrokesMaxBytes = 16 * 1024 * 1024;
constexpr size_t kStrokesMaxPoints = 1000000;

// Parses a strokes file's text; false with "FILE: /3/radius: what was expected" in
// `error` at the first thing wrong.
bool parse_strokes(std::string_view text, const std::string& file, std::vector<Stroke>& out, std::string& error);
// The strokes as such a file (what the editor's "Copy strokes" gives).
std::string strokes_to_json(const std::vector<Stroke>& strokes);
// Applies a stroke to `maps` (one coat's); returns the texels it changed. The same
// dabs as a StrokePainter given its points one by one.
TexelRect apply_stroke(GroomMaps& maps, const TexelSurface& surface, const Stroke& stroke);

// A stroke painted as it is drawn (the editor's, a point each frame): each point
// added dabs the path since the last one, so that the maps are at every moment what
// apply_stroke gives for the points so far, and the texels changed can be uploaded
// at once. A stroke of one point dabs once, at finish().
class StrokePainter {
public:
    explicit StrokePainter(Stroke settings);  // its points are ignored
    TexelRect add(GroomMaps& maps, const TexelSurface& surface, glm::vec3 point);
    TexelRect finish(GroomMaps& maps, const TexelSurface& surface);
    // The settings with the points as added (not snapped): the stroke as recorded.
    const Stroke& stroke() const { return stroke_; }

private:
    Stroke stroke_;
    glm::vec3 last_{0.0f};  // the last point, snapped to the surface
    float carry_ = 0.0f;    // how far along the next dab lies past the last point
    bool finished_ = false;
};

}  // namespace furlab
