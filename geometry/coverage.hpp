// coverage.hpp: what a pixel full of sub-pixel strands should show, for the
// band-limited fur function. Such a pixel averages many positions of the pattern, so
// each shell must be blended with the *mean* of what it contributes over the pattern,
// not with its coverage at the pixel centre. Because the strands of a layer cover a
// subset of the layer below, blending each layer with its mean coverage would compound
// over N layers; instead this computes, for every layer k, the mean opacity T_k of the
// stack k..N over the distribution of the seed's value, and each layer's alpha is
// (T_k - T_k+1) / (1 - T_k+1): then the stack's composite is the pattern's average.
// It also computes how much the tilted strand normals spread (for filtering the
// lighting the way Toksvig filters normal maps). For the strands pattern the same
// tables come from the strands' mean disc areas per layer. Pure CPU.
#pragma once

#include "params/fur_params.hpp"

#include <vector>

namespace furlab {

// Distribution of u = |sin a + sin b| / 2 over a full period of (a, b): `bins`
// equal-width bins over [0, 1], summing to 1. Computed once.
const std::vector<float>& value_distribution();

struct SubpixelTables {
    std::vector<float> layer_alpha;  // index k-1 for shell k = 1..N: the alpha of a pixel
                                     // full of sub-pixel strands seen along the normal
    std::vector<float> layer_mean;   // the layer's mean coverage alone: the alpha when
                                     // the view is so oblique that each layer shows other
                                     // strands (their coverages are then independent)
    float tilt_spread = 1.0f;        // mean length of the unit tilted normals averaged
                                     // over the pattern (1: no spread)
};

// For the shells, sharpness, density and normal tilt of `p` (seed), or its shells,
// strand shape and normal tilt (strands): of its first coat, a look as one coat
// draws it (coat_params).
SubpixelTables subpixel_tables(const Look& p);

}  // namespace furlab
