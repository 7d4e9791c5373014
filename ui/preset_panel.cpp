// preset_panel.cpp: the preset panel (see header).
#include "ui/preset_panel.hpp"

#include <imgui.h>

namespace furlab {

namespace {
constexpr const char* kDiscardPopup = "Discard unsaved changes?";
}

PresetAction request_load(PresetPanelState& s, const std::string& path) {
    if (!s.unsaved) return {PresetAction::load, path, {}};
    s.pending_load = path;
    return {};
}

PresetAction draw_preset_panel(PresetPanelState& s) {
    PresetAction action;
    ImGui::Text("%s%s", s.current_name.c_str(), s.unsaved ? "  (unsaved changes)" : "");
    if (ImGui::Button("Save")) action = {s.current_path.empty() ? PresetAction::save_as : PresetAction::save, {}, s.current_name};
    ImGui::SameLine();
    ImGui::SetNextItemWidth(140);
    ImGui::InputTextWithHint("##save-as-name", "new name", s.save_as_name, sizeof s.save_as_name);
    ImGui::SameLine();
    if (ImGui::Button("Save As") && s.save_as_name[0]) action = {PresetAction::save_as, {}, s.save_as_name};
    if (ImGui::Button("Copy look")) action = {PresetAction::copy, {}, {}};
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Copy the look to the clipboard as preset JSON, to paste in a chat");
    ImGui::SameLine();
    if (ImGui::Button("Paste look")) action = {PresetAction::paste, {}, {}};
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Load preset JSON from the clipboard");
    ImGui::TextDisabled("or drop a .json file on the window");

    for (const char* section : {"Library", "Yours"}) {
        const bool library = section[0] == 'L';
        ImGui::TextDisabled("%s", section);
        bool any = false;
        for (const PresetEntry& e : s.entries) {
            if (e.library != library) continue;
            any = true;
            if (ImGui::Selectable((e.name + "##" + e.path).c_str(), e.path == s.current_path)) {
                PresetAction a = request_load(s, e.path);
                if (a.kind != PresetAction::none) action = a;
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", e.path.c_str());
        }
        if (!any) ImGui::TextDisabled("  (none yet)");
    }
    for (const std::string& m : s.messages) ImGui::TextWrapped("%s", m.c_str());

    if (!s.pending_load.empty()) ImGui::OpenPopup(kDiscardPopup);
    if (ImGui::BeginPopupModal(kDiscardPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("The look has unsaved changes. Load %s anyway?", s.pending_load.c_str());
        if (ImGui::Button("Discard and load")) {
            action = {PresetAction::load, s.pending_load, {}};
            s.pending_load.clear();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Keep editing")) {
            s.pending_load.clear();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    return action;
}

}  // namespace furlab
