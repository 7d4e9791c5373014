// restore_dialog.cpp: the offer of an autosaved look at start (see header).
#include "ui/restore_dialog.hpp"

#include "ui/window_keep.hpp"

#include <imgui.h>

namespace furlab {

namespace {
constexpr const char* kPopup = "Restore the unsaved look?";
}

RestoreChoice draw_restore_dialog(RestoreDialogState& s) {
    RestoreChoice choice = RestoreChoice::none;
    s.rects.clear();
    if (!s.open) return choice;
    if (!ImGui::IsPopupOpen(kPopup)) ImGui::OpenPopup(kPopup);
    const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return choice;
    ImGui::PushTextWrapPos(420.0f);
    ImGui::TextWrapped("furlab did not close normally last time. The look you were editing (%s) was autosaved "
                       "at %s.",
                       s.look_name.c_str(), s.when.c_str());
    ImGui::PopTextWrapPos();
    ImGui::Separator();
    if (ImGui::Button("Restore it")) choice = RestoreChoice::restore;
    s.rects["restore"] = WidgetRect::of_last_item();
    ImGui::SameLine();
    if (ImGui::Button("Discard it")) choice = RestoreChoice::discard;
    s.rects["discard"] = WidgetRect::of_last_item();
    ImGui::SameLine();
    if (ImGui::Button("Ask again next time") || escape_pressed()) choice = RestoreChoice::later;
    if (choice != RestoreChoice::none) {
        s.open = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return choice;
}

}  // namespace furlab
