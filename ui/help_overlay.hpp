// help_overlay.hpp: the editor's help window (F1, or the panel's "?" button): every
// shortcut and mouse action, from the one table in ui/shortcuts.hpp. A plain window
// in the middle of the viewport, not a modal, so the preview stays usable behind it;
// the editor closes it on F1 and Escape. ImGui only: no GL, no GLFW.
#pragma once

#include "ui/param_panel.hpp"

namespace furlab {

// Draws the help while *open; its close button clears *open. `rect` gets where it
// is, when given.
void draw_help_window(bool* open, WidgetRect* rect = nullptr);

}  // namespace furlab
