// window_keep.hpp: ImGui's side of keeping the editor usable whatever the window size:
// every top-level window (panel, stats, shader editor, dialogs) moved and shrunk back
// into the viewport each frame (the maths is window_fit.hpp's), and Escape closing the
// topmost popup (a colour picker, a context menu, a combo). Modal dialogs are not
// closed here: they treat Escape as their own Cancel, so that their state goes with
// them. Uses ImGui's internal window and popup lists; no GL, no GLFW.
#pragma once

#include "ui/view_area.hpp"

namespace furlab {

// Call after the frame's last End and before Render: each top-level window drawn this
// frame that is not inside `viewport` (with `margin` to spare) is moved and, if it
// must be, shrunk for the next frame. Tooltips and child windows are left alone.
void keep_windows_inside(const PanelRect& viewport, float margin);

// How many popups are open (0: none), for the editor's test events.
int open_popup_count();

// Closes the topmost popup unless it is a modal dialog; true if one was closed.
bool close_top_popup();

// Whether Escape was pressed this frame (for a modal's Cancel).
bool escape_pressed();

}  // namespace furlab
