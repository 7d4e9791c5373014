// window_fit.cpp: moving and shrinking a window into the viewport (see header).
#include "ui/window_fit.hpp"

#include <algorithm>

namespace furlab {

PanelRect fit_inside(const PanelRect& window, const PanelRect& viewport, float margin, float min_w, float min_h) {
    const float vw = viewport.x1 - viewport.x0, vh = viewport.y1 - viewport.y0;
    const float mx = std::min(margin, std::max(0.0f, vw * 0.5f - 1.0f));
    const float my = std::min(margin, std::max(0.0f, vh * 0.5f - 1.0f));
    const float room_w = std::max(0.0f, vw - 2.0f * mx), room_h = std::max(0.0f, vh - 2.0f * my);
    // Shrink first (never below the minimum, unless the room itself is smaller) ...
    const float w = std::min(std::max(window.x1 - window.x0, std::min(min_w, room_w)), room_w);
    const float h = std::min(std::max(window.y1 - window.y0, std::min(min_h, room_h)), room_h);
    // ... then move: the window keeps as much of its place as it can.
    const float x = std::clamp(window.x0, viewport.x0 + mx, viewport.x0 + mx + room_w - w);
    const float y = std::clamp(window.y0, viewport.y0 + my, viewport.y0 + my + room_h - h);
    return {x, y, x + w, y + h};
}

}  // namespace furlab
