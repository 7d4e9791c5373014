// uv_seams.hpp: how visible a mesh's UV seams are to the fur. The fur function is
// evaluated in texture space, so where an artist's UV islands meet (a seam: one edge
// of the surface, two different (s, t) on its sides) the strand pattern can break,
// and where islands are scaled differently the strands change size. This measures
// both on the prepared Mesh, for `furlab model` and the tests. Pure CPU, no GL; it
// does not change the mesh (reducing seams is the importer's or the shader's work).
#pragma once

#include "geometry/mesh.hpp"

#include <cstddef>

namespace furlab {

struct SeamReport {
    size_t edges = 0;       // edges shared by two faces, welded by position
    size_t seam_edges = 0;  // of those, the ones whose two faces disagree on (s, t) at both ends
    size_t pole_edges = 0;  // the ones that disagree at one end only (a fan round a pole)
    float seam_length_fraction = 0;  // seam edges' length over all shared edges' length
    // Mean |difference| of the fur value on the two sides of the seams, over the mean
    // |difference| between unrelated points of the mesh: 0 when the pattern runs on
    // across every seam, about 1 when the two sides have nothing to do with each other.
    float pattern_break = 0;
    float continuous_fraction = 0;  // seam edges (by length) where the pattern runs on
    // Strand size is the surface length one unit of (s, t) covers. Across each seam,
    // the larger side's over the smaller's: the median and 90th percentile, by length.
    float size_jump_median = 1, size_jump_p90 = 1;
    // Over the whole surface (by area): 90th over 10th percentile of strand size; the
    // sphere's is 1.6 (its strands narrow towards the poles).
    float size_spread = 1;
};

// Measures `mesh` for the seed's fur function at `frequency` (the parameter of that
// name; the pattern break is taken at the layer value the thresholds compare).
SeamReport measure_uv_seams(const Mesh& mesh, float frequency);

}  // namespace furlab
