// brush.hpp: the grooming brushes as pure functions on the groom's maps (GL-free, unit
// tested): a dab paints every texel whose surface point (texel_surface.hpp) lies within
// its radius in 3D, weighted by a smooth falloff, and says which texels it changed so
// that only those need uploading. The maps are what the look's map settings name:
// comb (a flow map: red, green along +s, +t, 128 none), length and density (white:
// the coat's own; black: none), colour (white: the coat's colours). Not here: strokes
// (strokes.hpp: a path of dabs), files, or drawing.
#pragma once

#include "assets/image.hpp"
#include "groom/texel_surface.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace furlab {

enum class Brush { comb, length, cut, density, color, puff, smooth, erase };
// The brushes' names in strokes files and the panel ("comb", "length", ...); false
// for an unknown one.
bool brush_from_name(std::string_view name, Brush& out);
const char* brush_name(Brush b);

enum class GroomMap { comb, length, density, color };
const char* groom_map_name(GroomMap m);  // "comb", "length", "density", "color"
// The map a brush paints (smooth and erase: the one `active` names).
GroomMap map_of(Brush b, GroomMap active);

struct GroomMaps {
    int size = 0;
    Image comb, length, density, color;  // size x size each, or empty: not painted yet
    Image& of(GroomMap m);
    const Image& of(GroomMap m) const;
};
// The texel a map holds where nothing is painted.
void neutral_texel(GroomMap m, uint8_t out[4]);
// `m` at `size` filled with its neutral texel (when it is empty).
void ensure_map(GroomMaps& maps, GroomMap m);

struct Dab {
    Brush brush = Brush::comb;
    glm::vec3 center{0.0f};     // on the surface, model space
    glm::vec3 direction{0.0f};  // the stroke's way here (comb), model space
    float radius = 0.1f;        // model units
    float strength = 1.0f;      // 0..1
    float falloff = 1.0f;       // the outer part of the radius the weight falls over: 1 soft, 0 hard
    bool invert = false;        // Ctrl: shrink, remove
    float value = 0.5f;         // cut: the length left, 0..1
    glm::vec3 color{1.0f};      // colour: the tint, 0..1
    GroomMap active = GroomMap::comb;  // what smooth and erase act on
};

// The texels a dab changed, as a rectangle (empty when none).
struct TexelRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive
    bool empty() const { return x1 < x0; }
    void add(int x, int y);
    void add(const TexelRect& r);
};

// Applies one dab; the maps it paints are created neutral first.
TexelRect apply_dab(GroomMaps& maps, const TexelSurface& surface, const Dab& dab);
// The weight of a dab at distance d: strength inside the radius's inner (1 - falloff),
// falling as (1 - u^2)^2 over the rest (u from 0 to 1 there); falloff 1 is
// strength (1 - (d/r)^2)^2 over the whole radius.
float dab_weight(float d, float radius, float strength, float falloff = 1.0f);

}  // namespace furlab
