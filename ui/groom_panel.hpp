// groom_panel.hpp: the Groom mode's brush settings at the top of the panel: the
// brush (comb, length, cut, density, colour, puff, smooth, erase), its radius in model
// units, strength and falloff, the cut's length and the colour's tint, X mirror, which
// coats a length, density or colour stroke paints (the coat shown, or all), the map
// smooth and erase act on, the fills from the surface, and "Copy strokes". Draws and
// returns what was asked; painting, undo and files are the editor's (no GL, no I/O).
#pragma once

#include "groom/fill.hpp"
#include "groom/strokes.hpp"
#include "ui/param_panel.hpp"

#include <map>
#include <string>

namespace furlab {

struct GroomPanelState {
    Brush brush = Brush::comb;
    float radius = 0.15f;  // model units: the model's radius is 1
    float strength = 0.5f, falloff = 1.0f;
    float cut_value = 0.5f;
    float color[3] = {0.55f, 0.35f, 0.2f};
    bool mirror_x = false;
    bool all_coats = true;                // length, density and colour: every coat's maps
    GroomMap active = GroomMap::length;   // what smooth and erase act on
    FillKind fill = FillKind::curvature;  // the fill's measure
    GroomMap fill_map = GroomMap::length;
    float fill_low = 1.0f, fill_high = 0.4f;
    // Distance: from a point clicked on the model (the next click after "Pick the point").
    bool picking_from = false, has_from = false;
    glm::vec3 fill_from{0.0f};
    float fill_reach = 0.5f;  // model units: where the measure reaches 1
    std::string note;  // under the brushes: why painting waits (the surface), overlaps
    std::map<std::string, WidgetRect> rects;  // "brush comb", "copy strokes", ... for tests
};

enum class GroomAction { none, copy_strokes, fill, leave };

// The settings as a stroke of this brush (coat left to the caller), and the fill.
Stroke stroke_settings(const GroomPanelState& s, bool invert);
Stroke fill_settings(const GroomPanelState& s);

// Draws the section into the current window; `strokes`: how many the groom holds.
GroomAction draw_groom_panel(GroomPanelState& s, size_t strokes, bool several_coats);

}  // namespace furlab
