// coat_tabs.hpp: the coat stack's tabs above the coat's settings (params/coats.hpp):
// one tab per coat, bottom up, and for the chosen coat its name, visibility, solo,
// order, duplicate and remove; "+" adds a coat from a template (undercoat, guard
// hairs) or as a copy of the chosen one. Edits change the look in place: the panel's
// commit_edits makes each one undo step (a rename when its field is left). Solo is
// the view's, not the look's: nothing is saved of it. ImGui only: no GL, no GLFW.
#pragma once

#include "params/coats.hpp"
#include "ui/param_panel.hpp"

#include <map>
#include <string>

namespace furlab {

struct CoatTabsState {
    int active = 0;  // the coat whose settings the panel shows
    int solo = -1;   // the coat drawn alone, or -1
    // Set by the code (an added or moved coat): the tab to select next frame.
    int select = -1;
    char name[64] = "";
    int name_of = -1;  // the coat `name` holds the text of
    // "compare": the coats side by side (ui/coat_compare.hpp) instead of one coat's settings.
    bool compare = false;
    // Filled each frame, for tests and tools: "coat tab N", "coat add", "coat add
    // undercoat", "coat add guard hairs", "coat add copy", "coat name", "coat visible",
    // "coat solo", "coat down", "coat up", "coat duplicate", "coat remove", "coat
    // compare", and in the compare view each cell's "compare coats.N.key".
    std::map<std::string, WidgetRect> rects;
};

// Draws the tabs and the chosen coat's controls. Returns true if the look changed.
bool draw_coat_tabs(Look& look, CoatTabsState& state);

// The look as the view shows it: with a coat soloed, every other coat hidden.
Look shown_look(const Look& look, const CoatTabsState& state);

// The chosen coat kept in range after the stack changed under it (undo, a preset).
void clamp_coat_tabs(const Look& look, CoatTabsState& state);

}  // namespace furlab
