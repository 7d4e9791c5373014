// teapot_data.hpp: the raw Utah teapot tables (Newell 1975, public domain): 32
// bicubic Bezier patches as zero-based indices into 306 control points, in Newell's
// frame (z up, base at z = 0). Data only; teapot.cpp turns it into a Mesh.
#pragma once

#include <array>

namespace furlab::teapot_data {

// Each patch is a 4x4 control net, row by row; corners are entries 0, 3, 12, 15.
extern const std::array<std::array<int, 16>, 32> kPatches;
// Control points as x, y, z.
extern const std::array<std::array<float, 3>, 306> kPoints;

}  // namespace furlab::teapot_data
