// strand_grid.hpp: the numbers the `strands` pattern derives from the field table once
// per frame (uploaded as uniforms, so no fragment recomputes them): the grid's cell
// counts from `frequency`, and how high a strand may reach so that its curled and
// clumped path never ends past `length`. Shared by the renderer, its sub-pixel tables
// and the tests. The strand function itself lives in shaders/strands.glsl only.
#pragma once

#include "params/fur_params.hpp"

namespace furlab {

struct StrandGrid {
    // Cells per unit of texture space along s and t. As many strands per unit area as
    // the seed's pattern has (two per period cell of pi/f_s by 2 pi/f: f^2/pi^2), with
    // twice the cells along s as along t, as the seed's 2 f s term (square cells on the
    // sphere, whose s runs twice as far as t). The s count is whole, so the grid closes
    // where s wraps from 1 to 0.
    float cells_s = 1.0f;
    float cells_t = 1.0f;
    // Lateral speed bound of a strand's centre, in cells per unit of height fraction:
    // curl_radius (2 min(curl, 1) + 2 pi curl) + 0.4 clumping (strands.glsl: the
    // curl's radius ramps as min(curl, 1) h (2 - h) while it turns 2 pi curl h, the
    // clump pull grows as 0.4 clumping h).
    float lateral_speed = 0.0f;
    // Height fraction a full-length strand reaches: length / |path velocity bound|, so
    // the arc length up to it is at most `length` (1 without curl or clumping).
    float reach = 1.0f;
    // How far a strand's disc reaches from its cell's centre, in cells: the largest over
    // the height of half the root jitter + the curl's radius + the clump pull + the
    // radius (which the taper shrinks as the pull grows).
    float cell_reach = 0.0f;
    // The shader searches only the nearest 2x2 cells (FURLAB_STRAND_NEAR4) when every
    // strand that can cover a point has its cell's centre within a cell of it along
    // each axis: cell_reach under 1, with a quarter cell to spare for the anti-aliased
    // edge (strands.glsl's ramp, 0.325 footprints wide outside the disc, reaches past
    // it only at footprints over 0.77, where the fade to the mean coverage leaves less
    // than 1/255 of it). Otherwise the 3x3 around the point's cell.
    bool near4 = false;
};

// For the first coat of `p`: a look as one coat draws it (coat_params, params/coats.hpp).
StrandGrid strand_grid(const Look& p);

// Model units per texture unit the grid assumes for a cell's size in space (the
// renderer's convention, shaders/layers.glsl: 1/pi texture units per model unit).
inline constexpr float kModelUnitsPerTextureUnit = 3.14159265f;

}  // namespace furlab
