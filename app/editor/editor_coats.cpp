// editor_coats.cpp: the coats in the editor's panel: the coat tabs (ui/coat_tabs.hpp)
// under a "coats" header, then the chosen coat's settings (or, with "compare", every
// coat's side by side: ui/coat_compare.hpp); while the search box has
// text, every coat's matching settings, each coat under its name, so a setting is
// found in every coat. The look-level settings are drawn before this (editor.cpp).
#include "app/editor/editor.hpp"

#include "ui/coat_compare.hpp"
#include "ui/param_search.hpp"

#include <imgui.h>

namespace furlab::cli {

void Editor::draw_coat_settings() {
    const bool searching = panel_.search[0] != '\0';
    clamp_coat_tabs(params_, coats_);
    // Coat 0's keys are the bare ones ("length"), as before coats; the others' are
    // their setting paths ("coats.1.length"), which the map browser takes back.
    auto part = [](int c) {
        return ParamPart{ParamPart::all_but, "scene", ParamPart::coat, c};
    };
    if (searching) {
        for (int c = 0; c < coat_count(params_); ++c) {
            // Only a coat with a match gets its name: the search shows where each hit lives.
            bool any = false;
            for (const FieldInfo& f : fields()) any |= f.scope == Scope::coat && field_matches(f, panel_.search);
            if (!any) break;
            ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1.0f), "coat %d: %s", c, coat_holder(params_, c).name.c_str());
            draw_param_widgets(params_, panel_, part(c));
        }
        return;
    }
    ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
    const bool open = ImGui::CollapsingHeader("coats");
    panel_.group_rects["coats"] = WidgetRect::of_last_item();
    if (!open) return;
    if (draw_coat_tabs(params_, coats_)) test_event("coats " + std::to_string(coat_count(params_)) + " active " +
                                                    std::to_string(coats_.active));
    // Side by side, every coat a column; else the chosen coat's settings.
    if (coats_.compare) draw_coat_compare(params_, coats_, panel_);
    else draw_param_widgets(params_, panel_, part(coats_.active));
}

}  // namespace furlab::cli
