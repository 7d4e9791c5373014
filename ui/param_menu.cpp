// param_menu.cpp: a panel row's right-click menu (see header).
#include "ui/param_menu.hpp"

#include "params/param_parse.hpp"
#include "params/setting_text.hpp"

#include <imgui.h>

namespace furlab {

// A row's right-click menu: reset, copy and paste its value, and copy it as the
// `--set` argument that gives the command line the same value. True if it changed
// the look.
bool field_menu(Look& p, const FieldInfo& f, int coat, const std::string& id, bool differs, PanelState& s) {
    if (!ImGui::BeginPopup(id.c_str())) return false;
    bool changed = false;
    auto item = [&](const char* label, const char* rect, bool enabled = true) {
        const bool picked = ImGui::MenuItem(label, nullptr, false, enabled);
        if (!ImGui::IsWindowAppearing()) s.menu_rects[rect] = WidgetRect::of_last_item();
        return picked;
    };
    auto copy = [&](const std::string& text) {
        ImGui::SetClipboardText(text.c_str());
        s.copied = text;
    };
    if (item("Reset to default", "reset", differs)) {
        reset_field(p, f, coat);
        changed = true;
    }
    if (item("Copy value", "copy value")) copy(exact_value(f, p, coat));
    const char* clip = ImGui::GetClipboardText();
    if (item("Paste value", "paste value", clip && *clip)) {
        if (ParseResult r = apply_value(p, f, clip, coat); r.ok) changed = true;
        else s.message = "paste: " + r.error;
    }
    if (item("Copy as --set", "copy as --set")) copy(set_argument(f, p, coat));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", ("The command line's " + set_argument(f, p, coat) + ": furlab render with it draws "
                                 "this value").c_str());
    ImGui::EndPopup();
    return changed;
}


}  // namespace furlab
