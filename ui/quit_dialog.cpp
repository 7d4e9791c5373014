// quit_dialog.cpp: the unsaved-work question on quit (see header).
#include "ui/quit_dialog.hpp"

#include <imgui.h>

namespace furlab {

namespace {
constexpr const char* kPopup = "Quit furlab?";

void record(QuitDialogState& s, const std::string& name) {
    s.rects[name] = WidgetRect::of_last_item();
}
}  // namespace

QuitChoice draw_quit_dialog(QuitDialogState& s) {
    QuitChoice choice = QuitChoice::none;
    s.rects.clear();
    if (!s.open) return choice;
    if (!ImGui::IsPopupOpen(kPopup)) ImGui::OpenPopup(kPopup);
    const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        if (!s.shader_files.empty()) {
            ImGui::TextUnformatted("These shader files have unsaved edits:");
            for (const std::string& f : s.shader_files) ImGui::BulletText("%s", f.c_str());
        }
        if (s.look_unsaved)
            ImGui::TextWrapped("The look has changes not saved to a preset (%s); Cancel, then Save or Save As "
                               "on the presets panel, to keep them.",
                               s.look_name.c_str());
        for (const std::string& m : s.messages) ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.4f, 1.0f), "%s", m.c_str());
        ImGui::Separator();
        if (!s.shader_files.empty()) {
            if (ImGui::Button("Save the shaders and quit")) choice = QuitChoice::save_and_quit;
            record(s, "save_and_quit");
            ImGui::SameLine();
        }
        if (ImGui::Button("Quit without saving")) choice = QuitChoice::quit;
        record(s, "quit");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) choice = QuitChoice::cancel;
        record(s, "cancel");
        if (choice == QuitChoice::quit || choice == QuitChoice::cancel) {
            s.open = false;
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    return choice;
}

}  // namespace furlab
