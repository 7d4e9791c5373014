// shortcuts.cpp: the shortcut tables (a data table) and their plain-text form (see
// header).
#include "ui/shortcuts.hpp"

#include <algorithm>
#include <cstring>

namespace furlab {

namespace {

constexpr Shortcut kKeys[] = {
    {"F1", "show or hide this help"},
    {"F", "frame the model (after a change of model or fur length)"},
    {"F2", "show or hide the Stats window"},
    {"Space", "play or pause the model's clip (the timeline, for a model with clips)"},
    {"F3", "show or hide the shader editor"},
    {"Ctrl+S", "in the shader editor: save the shader and rebuild"},
    {"Ctrl+F", "search the parameters"},
    {"Ctrl+E", "export a turntable (PNG sequence or animated WebP)"},
    {"Ctrl+Z", "undo"},
    {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
    {"F12", "screenshot of the preview, into the working directory"},
    {"Shift+F12", "screenshot of the window, panels included"},
    {"Escape", "close the topmost menu or dialog (its Cancel), or this help"},
    {"Ctrl+Q", "quit (asking first about unsaved shader edits or look)"},
    {"Tab, Shift+Tab", "in a number being typed: type the next, or the previous, one"},
    {"Up, Down", "step the focused number (outlined) by a hundredth of its range, or by one;"
                 " Shift: a tenth of that; Ctrl: ten times"},
    {"Enter", "type the focused number"},
    {"G", "Groom mode on or off: the left mouse paints on the model"},
    {"[, ]", "in Groom mode: a smaller or larger brush"},
    {"1 ... 8", "in Groom mode: comb, length, cut, density, colour, puff, smooth, erase"},
};

constexpr Shortcut kMouse[] = {
    {"Left-drag in the view", "orbit the camera around the model"},
    {"Shift+left-drag", "turn the model itself (its Model rotation; one undo step a drag)"},
    {"Ctrl+left-drag", "place the light: it comes from the point of the model under the cursor"},
    {"Middle/right-drag", "pan: the point under the cursor stays under it"},
    {"Shift+right-drag", "turn the environment about the up axis (one undo step a drag)"},
    {"Wheel", "zoom"},
    {"Groom mode: left-drag on the model", "paint with the brush (Ctrl: shrink or remove); one undo step a stroke"},
    {"Groom mode: Alt+left-drag, middle-drag, or a drag that starts off the model", "orbit the camera (right-drag pans)"},
    {"Drag on a number", "scrub it (the field's width spans its range); Shift: a tenth as far; Ctrl: snap"},
    {"Click, double-click or Ctrl+click a number", "type it (Enter takes it, Escape puts the old one back)"},
    {"Right-click a parameter", "reset, copy, paste, or copy it as --set"},
    {"Right-click a group header", "reset the whole group"},
    {"Right-click your preset", "rename or delete it"},
    {"Hover a preset", "its description and thumbnail"},
    {"Drop a .json file", "load it as a preset (dropped on the window)"},
};

}  // namespace

std::span<const Shortcut> editor_keys() { return kKeys; }
std::span<const Shortcut> editor_mouse() { return kMouse; }

std::string shortcuts_as_text(int indent) {
    std::string text;
    for (auto table : {editor_keys(), editor_mouse()}) {
        size_t width = 0;  // each table aligned on its own
        for (const Shortcut& s : table) width = std::max(width, std::strlen(s.keys));
        for (const Shortcut& s : table)
            text += std::string(indent, ' ') + s.keys + std::string(width + 2 - std::strlen(s.keys), ' ') + s.action +
                    "\n";
    }
    return text;
}

}  // namespace furlab
