// preset_panel.hpp: the editor's preset panel: the library's and the user's presets
// (click to load), Save and Save As, a marker when the look has unsaved changes, a
// confirmation before unsaved changes are dropped, copy/paste of the look as preset
// JSON through the clipboard, and the messages of the last load or save. It only
// reports what the artist asked for; the app reads and writes the files. The
// entries are the preset library's listing (presets/preset_library.hpp).
#pragma once

#include "presets/preset_library.hpp"

#include <string>
#include <vector>

namespace furlab {

struct PresetPanelState {
    std::vector<PresetEntry> entries;
    std::string current_name = "untitled";
    std::string current_path;          // empty until saved or loaded from a user preset
    bool unsaved = false;              // the look differs from what was loaded or saved
    std::vector<std::string> messages; // warnings and errors of the last action
    char save_as_name[128] = "";
    std::string pending_load;          // waiting for the discard confirmation
};

struct PresetAction {
    enum Kind { none, load, save, save_as, copy, paste } kind = none;
    std::string path;  // load
    std::string name;  // save_as
};

// Draws the panel into the current window; returns at most one action per frame.
PresetAction draw_preset_panel(PresetPanelState& state);

// Asks before a load that would drop unsaved changes (used for drag-drop too): returns
// the action to carry out now (load, or none while the confirmation is open).
PresetAction request_load(PresetPanelState& state, const std::string& path);

}  // namespace furlab
