// quit_dialog.hpp: the question asked when the artist closes furlab with work that
// is not saved: shader files edited in the shader editor and a look that differs
// from its preset. "Save and quit" saves both (the look to its preset file, or, when
// it has none, as a new preset under the name asked for here); "Quit without saving"
// and "Cancel" (also Escape) are the other ways out. Nothing unsaved is dropped
// without the artist saying so. The dialog is sized to its content. It only draws and
// reports the choice; the app saves and quits. No GL, no files.
#pragma once

#include "ui/param_panel.hpp"

#include <map>
#include <string>
#include <vector>

namespace furlab {

struct QuitDialogState {
    bool open = false;                     // set by the app when a close is held back
    std::vector<std::string> shader_files;  // names of the shader files with unsaved edits
    bool look_unsaved = false;
    std::string look_name;                 // the preset the look came from, for the text
    bool look_has_file = false;            // false: saving it needs the name below
    char new_name[128] = "";               // the name to save an untitled look as
    std::vector<std::string> messages;     // e.g. a save that failed
    std::map<std::string, WidgetRect> rects;  // the buttons, for tests
};

enum class QuitChoice {
    none,           // still asking
    save_and_quit,  // save the shader files and the look (as new_name without a file), then quit
    quit,           // quit, dropping what is unsaved
    cancel,         // go back to work
};

// Opens the modal when state.open is set; returns the choice once made.
QuitChoice draw_quit_dialog(QuitDialogState& state);

// What the dialog says of the look, true to where it came from: changes to the
// artist's preset, changes to a library preset (which stays as it is), or a look
// never saved; empty when the look has nothing unsaved.
std::string unsaved_look_text(const QuitDialogState& state);

}  // namespace furlab
