// help_overlay.cpp: the help window (see header).
#include "ui/help_overlay.hpp"

#include "ui/shortcuts.hpp"

#include <imgui.h>

namespace furlab {

namespace {
void table(const char* id, std::span<const Shortcut> rows) {
    if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) return;
    for (const Shortcut& s : rows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.keys);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.action);
    }
    ImGui::EndTable();
}
}  // namespace

void draw_help_window(bool* open, WidgetRect* rect) {
    if (!*open) return;
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    // In the middle each time it opens: it is read, then closed, never arranged.
    ImGui::SetNextWindowPos(ImVec2(d.x * 0.5f, d.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.94f);
    if (ImGui::Begin("Help (F1)", open,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                         ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::TextUnformatted("Keyboard");
        table("##keys", editor_keys());
        ImGui::Spacing();
        ImGui::TextUnformatted("Mouse");
        table("##mouse", editor_mouse());
        ImGui::Spacing();
        ImGui::TextDisabled("F1 or Escape closes this help.");
    }
    if (rect) *rect = WidgetRect::of_current_window();
    ImGui::End();
}

}  // namespace furlab
