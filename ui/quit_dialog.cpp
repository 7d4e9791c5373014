// quit_dialog.cpp: the unsaved-work question on quit (see header).
#include "ui/quit_dialog.hpp"

#include "ui/window_keep.hpp"

#include <imgui.h>

namespace furlab {

namespace {
constexpr const char* kPopup = "Quit furlab?";

void record(QuitDialogState& s, const std::string& name) {
    s.rects[name] = WidgetRect::of_last_item();
}
}  // namespace

std::string unsaved_look_text(const QuitDialogState& s) {
    if (!s.look_unsaved) return "";
    if (s.look_has_file) return "The look has changes not saved to its preset, " + s.look_name + ".";
    // A library preset is kept as it is, so its changes need a preset of the artist's
    // own; an untitled look was never saved at all.
    if (s.look_name.empty() || s.look_name == "untitled")
        return "The look has never been saved to a preset. To save it, name it:";
    return "The look has changes to the library preset " + s.look_name +
           ", which stays as it is. To keep them, save them as a preset of yours; name it:";
}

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
        // A fixed wrap width: wrapped text in a window sized to its content would
        // otherwise make a tall, narrow dialog.
        ImGui::PushTextWrapPos(420.0f);
        if (s.look_unsaved) ImGui::TextWrapped("%s", unsaved_look_text(s).c_str());
        if (s.look_unsaved && !s.look_has_file) {
            ImGui::SetNextItemWidth(260.0f);
            if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
            ImGui::InputTextWithHint("##look-name", "name", s.new_name, sizeof s.new_name);
        }
        for (const std::string& m : s.messages) ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.4f, 1.0f), "%s", m.c_str());
        ImGui::PopTextWrapPos();
        ImGui::Separator();
        const bool needs_name = s.look_unsaved && !s.look_has_file && !s.new_name[0];
        if (ImGui::Button("Save and quit")) {
            if (needs_name) s.messages = {"name the look first"};
            else choice = QuitChoice::save_and_quit;
        }
        record(s, "save_and_quit");
        ImGui::SameLine();
        if (ImGui::Button("Quit without saving")) choice = QuitChoice::quit;
        record(s, "quit");
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || escape_pressed()) choice = QuitChoice::cancel;
        record(s, "cancel");
        if (choice == QuitChoice::quit || choice == QuitChoice::cancel) {
            s.open = false;
            s.messages.clear();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    return choice;
}

}  // namespace furlab
