// window_fit.hpp: keeps a window inside the viewport. A layout saved in a big session
// (a panel at x=860, 780 px tall) must not come back off-screen in a smaller window,
// where its labels, buttons and scrollbar could not be reached and nothing would say
// how to recover. Plain maths on rectangles (no ImGui calls, no GL), unit-tested; the
// editor applies it to every window on start and on resize.
#pragma once

#include "ui/view_area.hpp"

namespace furlab {

// `window` moved, then shrunk if it must be, so that it lies inside `viewport` with
// `margin` pixels to spare (less when the viewport is smaller than twice the margin).
// A window that already fits is returned unchanged. Sizes never go below `min_w` x
// `min_h` unless the viewport itself is smaller.
PanelRect fit_inside(const PanelRect& window, const PanelRect& viewport, float margin = 0.0f,
                     float min_w = 120.0f, float min_h = 80.0f);

}  // namespace furlab
