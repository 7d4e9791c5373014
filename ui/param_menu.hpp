// param_menu.hpp: the right-click menu of one row of the parameter panel: reset to
// default, copy value, paste value, and copy as `--set` (params/setting_text.hpp), the
// argument with which `furlab render` draws the same value. Internal to ui/ (the
// panel, param_panel.cpp, opens it). ImGui only.
#pragma once

#include "params/fur_params.hpp"
#include "ui/param_panel.hpp"

#include <string>

namespace furlab {

// Draws the menu `id` while it is open; true if it changed `p`. `differs`: whether the
// setting differs from its default (reset is offered only then).
bool field_menu(Look& p, const FieldInfo& f, int coat, const std::string& id, bool differs, PanelState& s);

}  // namespace furlab
