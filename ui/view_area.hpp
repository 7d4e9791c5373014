// view_area.hpp: the part of the editor window the preview's model should be centred
// in: the span between the panels along the window's left and right sides (the
// parameter panel, the shader editor), so a model is not drawn under them. Plain
// maths on rectangles (no ImGui calls, no GL), so it is unit-tested.
#pragma once

#include <span>

namespace furlab {

struct PanelRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels, y down
};

struct FreeSpan {
    float x0 = 0, x1 = 0;
    float width() const { return x1 - x0; }
};

// Panels with their middle left of the window's middle bound the free span on the
// left, the others on the right. A panel shorter than a quarter of the window (a
// collapsed one, the stats overlay) leaves the view free. When the panels leave less
// than a fifth of the width, the whole width is returned: centring a model in a
// sliver would only push it under a panel.
FreeSpan free_span(float window_width, float window_height, std::span<const PanelRect> panels);

// The horizontal Camera::shift (normalised device x) that puts the target in the
// middle of `span`.
float center_shift(const FreeSpan& span, float window_width);

}  // namespace furlab
