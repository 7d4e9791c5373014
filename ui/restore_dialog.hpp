// restore_dialog.hpp: the question asked at start when the last session did not end
// cleanly (furlab was killed or crashed) and left an autosaved look: restore it, or
// discard it. Escape (or closing) leaves it for the next start. It only draws and
// reports the choice; the editor reads and removes the file. No GL, no files.
#pragma once

#include "ui/param_panel.hpp"

#include <map>
#include <string>

namespace furlab {

struct RestoreDialogState {
    bool open = false;
    std::string look_name;  // the autosaved look's preset name
    std::string when;       // "14:02", when it was autosaved
    std::map<std::string, WidgetRect> rects;  // the buttons, for tests
};

enum class RestoreChoice { none, restore, discard, later };

RestoreChoice draw_restore_dialog(RestoreDialogState& state);

}  // namespace furlab
