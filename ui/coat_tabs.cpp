// coat_tabs.cpp: the coat stack's tabs (see header).
#include "ui/coat_tabs.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace furlab {

namespace {
void remember(CoatTabsState& s, const std::string& name) { s.rects[name] = WidgetRect::of_last_item(); }
void choose(CoatTabsState& s, int coat) {
    s.active = coat;
    s.select = coat;
    s.name_of = -1;
}
}  // namespace

void clamp_coat_tabs(const Look& look, CoatTabsState& s) {
    const int n = coat_count(look);
    if (s.active >= n) choose(s, n - 1);
    if (s.solo >= n) s.solo = -1;
}

Look shown_look(const Look& look, const CoatTabsState& s) {
    if (s.solo < 0 || s.solo >= coat_count(look)) return look;
    Look shown = look;
    for (int c = 0; c < coat_count(shown); ++c) coat_holder(shown, c).visible = c == s.solo;
    return shown;
}

bool draw_coat_tabs(Look& look, CoatTabsState& s) {
    s.rects.clear();
    clamp_coat_tabs(look, s);
    bool changed = false;
    const int n = coat_count(look);
    if (ImGui::BeginTabBar("coats", ImGuiTabBarFlags_FittingPolicyScroll)) {
        for (int c = 0; c < n; ++c) {
            const Coat& coat = coat_holder(look, c);
            // The label by name, the ID by place: a rename keeps the tab.
            std::string label = coat.name + (coat.visible ? "" : " (hidden)") +
                                (s.solo == c ? " (solo)" : "") + "###coat" + std::to_string(c);
            const ImGuiTabItemFlags flags = s.select == c ? ImGuiTabItemFlags_SetSelected : 0;
            const bool open = ImGui::BeginTabItem(label.c_str(), nullptr, flags);
            remember(s, "coat tab " + std::to_string(c));
            if (open) {
                if (s.select < 0 || s.select == c) s.active = c;
                ImGui::EndTabItem();
            }
        }
        s.select = -1;
        ImGui::EndTabBar();
    }
    Coat& coat = coat_holder(look, s.active);
    if (s.name_of != s.active) {
        std::snprintf(s.name, sizeof s.name, "%s", coat.name.c_str());
        s.name_of = s.active;
    }
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.0f);
    if (ImGui::InputText("##coat-name", s.name, sizeof s.name)) {
        coat.name = s.name;
        changed = true;
    } else if (!ImGui::IsItemActive() && coat.name != s.name) {
        std::snprintf(s.name, sizeof s.name, "%s", coat.name.c_str());
    }
    remember(s, "coat name");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The coat's name, as its tab and presets show it");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("visible", &coat.visible);
    remember(s, "coat visible");
    ImGui::SameLine();
    bool solo = s.solo == s.active;
    if (ImGui::Checkbox("solo", &solo)) s.solo = solo ? s.active : -1;
    remember(s, "coat solo");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show this coat alone (the view only: the look keeps every coat)");

    auto button = [&](const char* label, const char* rect, bool enabled, const char* tip) {
        if (!enabled) ImGui::BeginDisabled();
        const bool pressed = ImGui::SmallButton(label);
        if (!enabled) ImGui::EndDisabled();
        remember(s, rect);
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tip);
        ImGui::SameLine();
        return pressed && enabled;
    };
    // "+ coat" first in the row of stack edits (a popup opened from the tab bar's own
    // TabItemButton never showed in ImGui 1.86: opened and begun in the bar's ID scope).
    if (n >= kMaxCoats) ImGui::BeginDisabled();
    if (ImGui::SmallButton("+ coat")) ImGui::OpenPopup("add-coat");
    if (n >= kMaxCoats) ImGui::EndDisabled();
    remember(s, "coat add");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Add a coat (at most %d)", kMaxCoats);
    ImGui::SameLine();
    if (ImGui::BeginPopup("add-coat")) {
        auto add = [&](const char* label, const char* rect, auto make) {
            const bool picked = ImGui::MenuItem(label);
            // Not on the popup's first frame: it is measured then, and placed after.
            if (!ImGui::IsWindowAppearing()) remember(s, rect);
            if (!picked) return;
            insert_coat(look, n, make());
            choose(s, n);
            changed = true;
        };
        add("Undercoat: short, dense, soft", "coat add undercoat",
            [&] { return coat_template(look, s.active, CoatTemplate::undercoat); });
        add("Guard hairs: long, sparse, glossy", "coat add guard hairs",
            [&] { return coat_template(look, s.active, CoatTemplate::guard_hairs); });
        add("Copy of this coat", "coat add copy", [&] {
            Coat copy = coat_holder(look, s.active);
            copy.name = unused_coat_name(look, copy.name);
            return copy;
        });
        ImGui::EndPopup();
    }
    if (button("down", "coat down", s.active > 0, "Move this coat one down the stack (its tab to the left)")) {
        move_coat(look, s.active, s.active - 1);
        choose(s, s.active - 1);
        changed = true;
    }
    if (button("up", "coat up", s.active + 1 < n, "Move this coat one up the stack (its tab to the right)")) {
        move_coat(look, s.active, s.active + 1);
        choose(s, s.active + 1);
        changed = true;
    }
    if (button("duplicate", "coat duplicate", n < kMaxCoats, "Add a copy of this coat above it")) {
        Coat copy = coat_holder(look, s.active);
        copy.name = unused_coat_name(look, copy.name);
        insert_coat(look, s.active + 1, copy);
        choose(s, s.active + 1);
        changed = true;
    }
    if (button("remove", "coat remove", n > 1, "Remove this coat (Ctrl+Z brings it back)")) {
        remove_coat(look, s.active);
        if (s.solo == s.active) s.solo = -1;
        else if (s.solo > s.active) --s.solo;
        choose(s, std::max(0, s.active - 1));
        changed = true;
    }
    ImGui::Checkbox("compare", &s.compare);
    remember(s, "coat compare");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Every coat's settings side by side, a column each");
    return changed;
}

}  // namespace furlab
