// imgui_context.hpp: an ImGui context for the UI tests, with no window and no GL: a
// display size, a fixed frame time, no ini file, and a built font atlas (ImGui needs
// one to lay text out). The tests drive it with synthetic mouse and keyboard input.
#pragma once

#include <imgui.h>

namespace furlab::test {

inline void create_imgui_context(ImVec2 display_size) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = display_size;
    io.DeltaTime = 1.0f / 60.0f;
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
}

}  // namespace furlab::test
