// preset_panel.hpp: the editor's preset panel: the library's and the user's presets
// (click to load; resting the pointer on one shows its description and thumbnail,
// with its path in grey; the user's own can be renamed and deleted from a right-click menu,
// deleting asks first), Save (which asks for a name when the look has none yet) and
// Save As, a marker when the look has unsaved changes, a confirmation before unsaved
// changes are dropped (which offers to save them first), and copy/paste of the look
// as preset JSON through the clipboard. It only reports what the artist asked for;
// the app reads and writes the files and says how it went in its status line. The
// entries are the preset library's listing (presets/preset_library.hpp). Every
// dialog here takes Escape as its Cancel.
#pragma once

#include "presets/preset_library.hpp"
#include "ui/param_panel.hpp"

#include <map>
#include <string>
#include <vector>

namespace furlab {

// A preset's thumbnail as the app uploaded it: ui/ makes no GL calls, so the editor
// turns the picture into a texture and hands over its ImGui id.
struct Thumbnail {
    ImTextureID texture = nullptr;
    int width = 0, height = 0;
};

struct PresetPanelState {
    std::vector<PresetEntry> entries;
    bool scanning = false;  // the listing is being made (off the frame loop): "scanning..."
    std::map<std::string, Thumbnail> thumbnails;  // by PresetEntry::thumbnail
    std::string hovered;    // the entry whose tooltip is shown (its path), for tests
    std::string current_name = "untitled";
    std::string current_path;          // empty until saved or loaded from a user preset
    bool unsaved = false;              // the look differs from what was loaded or saved
    // The app's comparison behind `unsaved`, kept until either look changes.
    LookRevision look_revision, saved_revision;
    KeptComparison look_as_saved;
    char save_as_name[128] = "";
    // What Save and Save As write as the description (the list's tooltip shows it);
    // set by the app to the loaded preset's.
    char description[512] = "";
    char name[128] = "";               // the name asked for by a dialog
    std::string pending_load;          // waiting for the discard confirmation
    bool asking_name = false;          // Save on a look with no file: the name dialog
    std::string pending_delete;        // a user preset waiting for the delete confirmation
    std::string renaming;              // the user preset whose menu is renaming it
    std::map<std::string, WidgetRect> rects;  // entries (by path) and buttons, for tests
};

struct PresetAction {
    // save_then_load: saves the look (to current_path, or as `name` when that is
    // empty), then loads `path` if the save worked.
    enum Kind { none, load, save, save_as, copy, paste, save_then_load, rename, remove } kind = none;
    std::string path;  // load, save_then_load, rename, remove
    std::string name;  // save_as, save_then_load, rename
};

// Draws the panel into the current window; returns at most one action per frame.
PresetAction draw_preset_panel(PresetPanelState& state);

// Asks before a load that would drop unsaved changes (used for drag-drop too): returns
// the action to carry out now (load, or none while the confirmation is open).
PresetAction request_load(PresetPanelState& state, const std::string& path);

// A path as the panel shows it: the file's name (the whole path goes in a tooltip).
std::string file_name_of(const std::string& path);

}  // namespace furlab
