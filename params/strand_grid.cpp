// strand_grid.cpp: the strands pattern's per-frame numbers (see header).
#include "params/strand_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace furlab {

StrandGrid strand_grid(const FurParams& p) {
    const float pi = std::numbers::pi_v<float>;
    StrandGrid g;
    g.cells_s = std::max(1.0f, std::round(std::numbers::sqrt2_v<float> * p.frequency / pi));
    g.cells_t = std::max(1.0f, p.frequency / (pi * std::numbers::sqrt2_v<float>));
    g.lateral_speed = p.curl_radius * (2.0f * std::min(p.curl, 1.0f) + 2.0f * pi * p.curl) + 0.4f * p.clumping;
    const float lateral = g.lateral_speed * kModelUnitsPerTextureUnit / g.cells_t;  // model units per unit h
    if (lateral <= 0.0f) g.reach = 1.0f;
    else g.reach = p.length > 0.0f ? p.length / std::hypot(p.length, lateral) : 0.0f;
    return g;
}

}  // namespace furlab
