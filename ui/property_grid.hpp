// property_grid.hpp: the panel's two-column layout, as Qt's property editor, Houdini's
// parameter pane and Unity's inspector lay it out: names on the left, values on the
// right, rows shaded alternately, a changed value's name marked and its reset button
// at the row's end. One ImGui table per group; every group's table has the same ID, so
// they share one name column, whose width the artist drags and ImGui keeps with the
// layout (imgui.ini). Not here: what a row's widget is (param_panel.cpp) or which rows
// are drawn. ImGui only.
#pragma once

#include <string>

namespace furlab {

// Begins a group's grid; false when ImGui has nothing to draw it into (then no row
// and no end_property_grid). `reset_width`: the name column back to its first width
// (View > Reset layout).
bool begin_property_grid(bool reset_width = false);
void end_property_grid();

// Starts a row with its name cell (`label`, marked when `changed`) and leaves ImGui in
// the value cell with the next item's width set so that the widget fills the cell
// but for `reserve` pixels of its own buttons and the row's reset button. Returns
// whether the name cell is hovered (for the caller's tooltip).
bool property_row(const std::string& label, bool changed, float reserve = 0.0f);
// After the row's widget (and the caller's own buttons): the reset button, shown only
// when `changed`, in the room property_row kept for it whether or not it shows, so a
// widget keeps its width when its value first changes. True when it was pressed.
bool property_reset(const std::string& id, bool changed, const std::string& tooltip);
// After a value's widget: an outline around it while it has the keyboard's focus (it
// was clicked, typed or tabbed to, and Up, Down, Enter and Tab act on it), in its
// window while that window is focused. ImGui draws its own only after keyboard
// navigation, which the panel does not use.
void property_focus_outline();
// The width of the reset button and its spacing.
float property_reset_width();

}  // namespace furlab
