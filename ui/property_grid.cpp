// property_grid.cpp: the two-column grid of the panel (see header).
#include "ui/property_grid.hpp"

#include <imgui.h>
#include <imgui_internal.h>

namespace furlab {
namespace {
// A warm accent for a changed name, readable on ImGui's dark theme (the default font
// has no bold face).
const ImVec4 kChanged(1.0f, 0.78f, 0.40f, 1.0f);
}  // namespace

bool begin_property_grid(bool reset_width) {
    const ImGuiTableFlags flags = ImGuiTableFlags_Resizable | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                  ImGuiTableFlags_SizingStretchProp;
    if (!ImGui::BeginTable("property grid", 2, flags)) return false;
    // The name column starts at two fifths of the panel; the values take the rest.
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch, 0.4f);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 0.6f);
    if (reset_width) ImGui::TableResetSettings(ImGui::GetCurrentTable());
    return true;
}

void end_property_grid() { ImGui::EndTable(); }

void property_focus_outline() {
    if (!ImGui::IsItemFocused() || !ImGui::IsWindowFocused()) return;
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    ImGui::GetWindowDrawList()->AddRect(ImVec2(lo.x - 1.0f, lo.y - 1.0f), ImVec2(hi.x + 1.0f, hi.y + 1.0f),
                                        ImGui::GetColorU32(ImGuiCol_NavHighlight), ImGui::GetStyle().FrameRounding,
                                        0, 2.0f);
}

float property_reset_width() { return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemSpacing.x; }

bool property_row(const std::string& label, bool changed, float reserve) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::AlignTextToFramePadding();
    if (changed) {
        // A dot before the name, and the name in the accent colour.
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const float h = ImGui::GetFrameHeight();
        ImGui::GetWindowDrawList()->AddCircleFilled(ImVec2(at.x + 3.0f, at.y + h * 0.5f), 2.5f,
                                                    ImGui::GetColorU32(kChanged));
        ImGui::SetCursorScreenPos(ImVec2(at.x + 9.0f, at.y));
        ImGui::TextColored(kChanged, "%s", label.c_str());
    } else {
        ImGui::SetCursorScreenPos(ImVec2(ImGui::GetCursorScreenPos().x + 9.0f, ImGui::GetCursorScreenPos().y));
        ImGui::TextUnformatted(label.c_str());
    }
    const bool hovered = ImGui::IsItemHovered();
    ImGui::TableSetColumnIndex(1);
    ImGui::SetNextItemWidth(-(reserve + property_reset_width()));
    return hovered;
}

bool property_reset(const std::string& id, bool changed, const std::string& tooltip) {
    if (!changed) return false;
    ImGui::SameLine();
    // Flush with the cell's right edge, where every row's reset button lines up.
    const float right = ImGui::GetCursorScreenPos().x + ImGui::GetContentRegionAvail().x;
    ImGui::SetCursorScreenPos(ImVec2(right - ImGui::GetFrameHeight(), ImGui::GetCursorScreenPos().y));
    // Not a tab stop: Tab goes from value to value, as in Blender.
    ImGui::PushItemFlag(ImGuiItemFlags_NoTabStop, true);
    const bool pressed = ImGui::ArrowButton(id.c_str(), ImGuiDir_Left);
    ImGui::PopItemFlag();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip.c_str());
    return pressed;
}

}  // namespace furlab
