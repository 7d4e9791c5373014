// preview_scale.cpp: see preview_scale.hpp.
#include "app/editor/preview_scale.hpp"

#include <algorithm>
#include <cmath>

namespace furlab {

float PreviewScale::update(bool interacting, double now, float previous_frame_ms) {
    // Learn the full-size cost from full-size frames only (a reduced frame says
    // little about it: the per-frame costs that do not shrink with the size remain).
    if (scale_ >= 1.0f && previous_frame_ms > 0.0f)
        full_ms_ = full_ms_ <= 0.0f ? previous_frame_ms : 0.8f * full_ms_ + 0.2f * previous_frame_ms;
    if (interacting) last_interaction_ = now;
    const bool active = enabled && now - last_interaction_ < settle_s;
    if (!active || full_ms_ <= budget_ms) {
        scale_ = 1.0f;
        return scale_;
    }
    // Most of a frame is per pixel, which goes with the area: the scale of a side is
    // the square root of the time ratio. Chosen when the interaction starts and kept
    // while it lasts, so the preview does not change size under the artist's drag.
    if (scale_ >= 1.0f) {
        float s = std::sqrt(budget_ms / full_ms_);
        s = std::floor(s * 20.0f) / 20.0f;  // steps of 0.05, rounded down: within budget
        scale_ = std::clamp(s, min_scale, 1.0f);
    }
    return scale_;
}

}  // namespace furlab
