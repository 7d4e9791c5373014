// window_keep.cpp: windows kept inside the viewport, Escape for popups (see header).
#include "ui/window_keep.hpp"

#include "ui/window_fit.hpp"

#include <imgui.h>
#include <imgui_internal.h>

namespace furlab {

void keep_windows_inside(const PanelRect& viewport, float margin) {
    ImGuiContext& g = *GImGui;
    for (ImGuiWindow* w : g.Windows) {
        if (!w->Active || w->Hidden) continue;
        if (w->Flags & (ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip)) continue;
        // Combos and menus place themselves beside what opened them, inside the screen.
        if ((w->Flags & ImGuiWindowFlags_Popup) && !(w->Flags & ImGuiWindowFlags_Modal)) continue;
        const PanelRect now{w->Pos.x, w->Pos.y, w->Pos.x + w->Size.x, w->Pos.y + w->Size.y};
        const PanelRect fit = fit_inside(now, viewport, margin);
        if (fit.x0 != now.x0 || fit.y0 != now.y0) ImGui::SetWindowPos(w, ImVec2(fit.x0, fit.y0));
        // A window sized to its content would grow back each frame; it is only moved.
        if (w->Flags & ImGuiWindowFlags_AlwaysAutoResize) continue;
        if (fit.x1 - fit.x0 != w->Size.x || fit.y1 - fit.y0 != w->Size.y)
            ImGui::SetWindowSize(w, ImVec2(fit.x1 - fit.x0, fit.y1 - fit.y0));
    }
}

int open_popup_count() { return GImGui->OpenPopupStack.Size; }

bool close_top_popup() {
    ImGuiContext& g = *GImGui;
    if (g.OpenPopupStack.Size == 0) return false;
    const ImGuiWindow* top = g.OpenPopupStack.back().Window;
    if (top && (top->Flags & ImGuiWindowFlags_Modal)) return false;
    ImGui::ClosePopupToLevel(g.OpenPopupStack.Size - 1, true);
    return true;
}

bool escape_pressed() { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false); }

}  // namespace furlab
