// strand_grid.cpp: the strands pattern's per-frame numbers (see header).
#include "params/strand_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace furlab {

StrandGrid strand_grid(const Look& p) {
    const Coat& c = p.coats[0];  // a look as one coat draws it (coat_params)
    const float pi = std::numbers::pi_v<float>;
    StrandGrid g;
    g.cells_s = std::max(1.0f, std::round(std::numbers::sqrt2_v<float> * c.frequency / pi));
    g.cells_t = std::max(1.0f, c.frequency / (pi * std::numbers::sqrt2_v<float>));
    g.lateral_speed = c.curl_radius * (2.0f * std::min(c.curl, 1.0f) + 2.0f * pi * c.curl) + 0.4f * c.clumping;
    const float lateral = g.lateral_speed * kModelUnitsPerTextureUnit / g.cells_t;  // model units per unit h
    if (lateral <= 0.0f) g.reach = 1.0f;
    else g.reach = c.length > 0.0f ? c.length / std::hypot(c.length, lateral) : 0.0f;
    // a + b h + k h (2 - h) over h in [0, 1]: concave, largest where b + k (2 - 2h) = 0.
    const float a = 0.5f * c.strand_jitter + c.thickness;
    const float b = 0.4f * c.clumping - c.thickness * c.taper;
    const float k = c.curl_radius * std::min(c.curl, 1.0f);
    const float h = k > 0.0f ? std::clamp(1.0f + b / (2.0f * k), 0.0f, 1.0f) : (b > 0.0f ? 1.0f : 0.0f);
    g.cell_reach = a + b * h + k * h * (2.0f - h);
    g.near4 = g.cell_reach + (p.view.antialias ? 0.25f : 0.0f) < 1.0f;
    return g;
}

}  // namespace furlab
