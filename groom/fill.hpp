// fill.hpp: filling a length, density or colour map from the surface, as Substance's
// mask generators do: by height, by facing up or down, by curvature (convex
// extremities, ears and paws and tails, against flat and hollow parts) or by distance
// from a point, so that shorter fur on the extremities needs no hand painting. Each
// texel's measure t (0..1; height and distance over the model, curvature by its spread
// over the surface, the 5th to the 95th percentile) becomes mix(low, high, t), blended
// into the map by the strength. GL-free; a strokes file's {"fill": ...} (strokes.hpp).
#pragma once

#include "groom/brush.hpp"

#include <string_view>

namespace furlab {

enum class FillKind { height, facing_up, facing_down, curvature, distance };
bool fill_from_name(std::string_view name, FillKind& out);
const char* fill_name(FillKind k);

struct Fill {
    FillKind kind = FillKind::height;
    GroomMap map = GroomMap::length;  // length, density or color (grey)
    float low = 0.0f, high = 1.0f;    // the map's value where t is 0 and 1
    float strength = 1.0f;
    glm::vec3 from{0.0f};  // distance: the point
    float radius = 1.0f;   // distance: t reaches 1 this far from it
};

// Fills `fill.map` of `maps` over every covered texel; returns the texels it changed.
TexelRect apply_fill(GroomMaps& maps, const TexelSurface& surface, const Fill& fill);

}  // namespace furlab
