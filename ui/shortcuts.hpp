// shortcuts.hpp: the one table of the editor's keyboard shortcuts and mouse actions,
// read by the help overlay (ui/help_overlay.hpp) and by `furlab --help` (the editor's
// command line), so that the two cannot drift apart. It only describes; the keys are
// read in app/editor/editor_input.cpp and the widgets' own mouse actions in ui/, and
// a shortcut added there gets its row here. No GL, no GLFW, no ImGui.
#pragma once

#include <span>
#include <string>

namespace furlab {

struct Shortcut {
    const char* keys;    // "Ctrl+Shift+Z", "Left-drag in the view"
    const char* action;  // what it does, one short line
};

std::span<const Shortcut> editor_keys();   // the keyboard
std::span<const Shortcut> editor_mouse();  // the mouse and drag-and-drop

// Both tables as plain text, one "keys  action" row a line, each line starting with
// `indent` spaces, for a --help text.
std::string shortcuts_as_text(int indent);

}  // namespace furlab
