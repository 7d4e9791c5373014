// coat_compare.cpp: the coats side by side (see header).
#include "ui/coat_compare.hpp"

#include "ui/param_search.hpp"
#include "ui/param_widget.hpp"
#include "ui/property_grid.hpp"

#include <imgui.h>

#include <string>

namespace furlab {

bool draw_coat_compare(Look& look, CoatTabsState& tabs, PanelState& panel) {
    const int n = coat_count(look);
    const ImGuiTableFlags flags = ImGuiTableFlags_Resizable | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                  ImGuiTableFlags_SizingStretchSame;
    if (!ImGui::BeginTable("coat compare", 1 + n, flags)) return false;
    ImGui::TableSetupColumn("setting", ImGuiTableColumnFlags_WidthStretch, 0.8f);
    for (int c = 0; c < n; ++c)
        ImGui::TableSetupColumn((coat_holder(look, c).name + "##column" + std::to_string(c)).c_str(),
                                ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableHeadersRow();
    // Differing rows: the accent of a changed name, faint, behind the whole row.
    const ImU32 differ = ImGui::GetColorU32(ImVec4(1.0f, 0.78f, 0.40f, 0.16f));
    const bool searching = panel.search[0] != '\0';
    bool changed = false;
    std::string_view group;
    for (const FieldInfo* f : field_table<Coat>()) {
        if (searching && !field_matches(*f, panel.search)) continue;
        bool differs = false;
        for (int c = 1; c < n; ++c) differs |= format_value(*f, look, c) != format_value(*f, look, 0);
        if (f->group != group) {
            group = f->group;
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::TextDisabled("%s", std::string(group).c_str());
        }
        ImGui::TableNextRow();
        if (differs) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, differ);
        ImGui::TableSetColumnIndex(0);
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted(std::string(f->label).c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip_text(*f).c_str());
        for (int c = 0; c < n; ++c) {
            ImGui::TableSetColumnIndex(1 + c);
            const std::string key = "coats." + std::to_string(c) + "." + std::string(f->key);
            ImGui::PushID(key.c_str());
            ImGui::SetNextItemWidth(-FLT_MIN);
            WidgetRect swatch{};
            changed |= field_widget(look, *f, c, swatch);
            tabs.rects["compare " + key] = WidgetRect::of_last_item();
            property_focus_outline();
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", (coat_holder(look, c).name + ": " + tooltip_text(*f)).c_str());
            ImGui::PopID();
        }
    }
    ImGui::EndTable();
    return changed;
}

}  // namespace furlab
