// view_area.cpp: see view_area.hpp.
#include "ui/view_area.hpp"

#include <algorithm>

namespace furlab {

FreeSpan free_span(float window_width, float window_height, std::span<const PanelRect> panels) {
    FreeSpan whole{0.0f, window_width};
    FreeSpan span = whole;
    for (const PanelRect& p : panels) {
        if (p.y1 - p.y0 < 0.25f * window_height || p.x1 <= p.x0) continue;
        if (p.x1 <= 0.0f || p.x0 >= window_width) continue;  // dragged off the window
        if (0.5f * (p.x0 + p.x1) < 0.5f * window_width) span.x0 = std::max(span.x0, p.x1);
        else span.x1 = std::min(span.x1, p.x0);
    }
    if (span.width() < window_width / 5.0f) return whole;
    return span;
}

float center_shift(const FreeSpan& span, float window_width) {
    if (window_width <= 0.0f) return 0.0f;
    return (span.x0 + span.x1) / window_width - 1.0f;
}

}  // namespace furlab
