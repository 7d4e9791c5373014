// coat_compare.hpp: the coats side by side. One row per coat setting, one value
// column per coat (named by the coat), every cell an editable widget of that coat;
// a row whose coats differ is tinted, so an undercoat tuned against its guard hairs
// shows what sets them apart at a glance. Edits change the look in place, as the
// panel's (commit_edits makes each one undo step). The search box filters its rows.
// Not here: the coat tabs (coat_tabs.hpp) or the look's own settings. ImGui only.
#pragma once

#include "ui/coat_tabs.hpp"
#include "ui/param_panel.hpp"

namespace furlab {

// Draws the view; true if the look changed. Cells' rects go to `tabs.rects` as
// "compare coats.N.key", the rows' names to `panel.name_rects` likewise.
bool draw_coat_compare(Look& look, CoatTabsState& tabs, PanelState& panel);

}  // namespace furlab
