// editor_input.cpp: the Editor's input: the GLFW callbacks (they find the Editor
// through the window's user pointer, so there is no global state), the queue that
// paces keys and characters into ImGui, this frame's shortcuts, the orbit camera, and
// the close that waits for the quit dialog. Not the actions the shortcuts start:
// those are read from asked_ by the other updates.
#include "app/editor/editor.hpp"
#include "geometry/orientation.hpp"

#include <imgui.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace furlab::cli {

namespace {
Editor* owner(GLFWwindow* w) { return static_cast<Editor*>(glfwGetWindowUserPointer(w)); }
}  // namespace

void Editor::on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
    owner(w)->input_.key(key, scancode, static_cast<InputQueue::Action>(action), mods);
}

void Editor::on_char(GLFWwindow* w, unsigned int codepoint) { owner(w)->input_.character(codepoint); }

void Editor::on_drop(GLFWwindow* w, int count, const char** paths) {
    for (int i = 0; i < count; ++i) owner(w)->dropped_.emplace_back(paths[i]);
}

void Editor::deliver_input() {
    input_.deliver(
        [&](int key, int scancode, int action, int mods) {
            if (action == GLFW_PRESS) key_presses_.push_back({key, mods});
            window_->imgui_key(key, scancode, action, mods);
        },
        [&](unsigned int c) { window_->imgui_char(c); });
    ImGuiIO& io = ImGui::GetIO();
    for (int b = 0; b < 5; ++b) io.MouseDown[b] = input_.mouse_down(b, io.MouseDown[b]);
    // A click is seen where it was made, not where the pointer has gone since.
    if (double x = 0, y = 0; input_.mouse_position(x, y)) io.MousePos = ImVec2(static_cast<float>(x), static_cast<float>(y));
}

void Editor::update_input() {
    ImGuiIO& io = ImGui::GetIO();
    // The camera frames the model when it changes (and on F), once this frame's
    // panels say how much of the window is free (update_view).
    asked_ = Requests{};
    asked_.reframe = model_key(params_) != view_.framed_model;
    // Groom mode: the left button paints (Ctrl: shrink or remove); Alt or Shift with
    // it, and the middle button, orbit (editor_groom.cpp).
    const bool painting = groom_mouse(!io.WantCaptureMouse);
    if (!io.WantCaptureMouse || painting) {
        ImVec2 d = io.MouseDelta;
        const bool left = ImGui::IsMouseDown(ImGuiMouseButton_Left) && !painting;
        if (left && io.KeyShift) {
            // Turn the model itself (the look's model_rotation, so renders, exports and
            // presets see the same pose), about the scene's up and x axes; one drag is
            // one undoable edit (recorded on release, below).
            if (!view_.turn_from) view_.turn_from = params_;
            glm::mat4 turn = glm::rotate(glm::mat4(1.0f), d.x * 0.01f, glm::vec3(0, 1, 0));
            turn = glm::rotate(turn, d.y * 0.01f, glm::vec3(1, 0, 0));
            const glm::mat4 before = model_orientation(UpAxis::y, "", params_.scene.model_rotation);
            params_.scene.model_rotation = rotation_degrees(turn * before);
        } else if (left && io.KeyCtrl && !groom_.on) {
            place_light(io.MousePos.x, io.MousePos.y);
        } else if (left || (groom_.on && ImGui::IsMouseDown(ImGuiMouseButton_Middle))) {
            view_.camera.yaw -= d.x * 0.008f;
            view_.camera.pitch = std::clamp(view_.camera.pitch + d.y * 0.008f, -1.5f, 1.5f);
        } else if (!painting && io.KeyShift && ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
            // Turn the environment about the up axis, as in Marmoset: the light moves
            // across the coat while the camera stays. One drag is one undoable edit.
            if (!view_.environment_from) view_.environment_from = params_;
            float& r = params_.scene.environment_rotation;
            r = std::remainder(r + d.x * 0.4f, 360.0f);
        } else if (!painting &&
                   (ImGui::IsMouseDown(ImGuiMouseButton_Middle) || ImGui::IsMouseDown(ImGuiMouseButton_Right))) {
            // The preview fills the window, so its height in the mouse's units is the
            // display's: the point under the cursor at the target's depth stays there.
            view_.camera.target += pan_offset(view_.camera, glm::vec2(d.x, d.y), io.DisplaySize.y);
        }
        if (io.MouseWheel != 0.0f)
            view_.camera.distance = std::clamp(view_.camera.distance * std::pow(0.9f, io.MouseWheel), 0.3f, 50.0f);
    }
    if (view_.turn_from && !(ImGui::IsMouseDown(ImGuiMouseButton_Left) && io.KeyShift)) {
        history_.record(*view_.turn_from, params_);
        view_.turn_from.reset();
        test_event("model turned to " + format_value(*find_field("model_rotation"), params_));
    }
    if (view_.environment_from && !(ImGui::IsMouseDown(ImGuiMouseButton_Right) && io.KeyShift)) {
        history_.record(*view_.environment_from, params_);
        view_.environment_from.reset();
        test_event("environment turned to " + format_value(*find_field("environment_rotation"), params_));
    }
    if (view_.light_from && !(ImGui::IsMouseDown(ImGuiMouseButton_Left) && io.KeyCtrl)) finish_light_drag();
    draw_light_handle();
    draw_brush_circle();
    asked_.keys = !key_presses_.empty();
    for (const KeyPress& k : key_presses_) {
        const bool ctrl = k.mods & GLFW_MOD_CONTROL, shift = k.mods & GLFW_MOD_SHIFT;
        if (k.key == GLFW_KEY_F12) (shift ? asked_.screenshot_ui : asked_.screenshot_preview) = true;
        if (k.key == GLFW_KEY_S && ctrl) asked_.save_shortcut = true;
        if (k.key == GLFW_KEY_F && ctrl) asked_.find = true;
        if (k.key == GLFW_KEY_E && ctrl) asked_.export_dialog = true;
        if (k.key == GLFW_KEY_ESCAPE) asked_.escape = true;
        if (k.key == GLFW_KEY_Q && ctrl) glfwSetWindowShouldClose(window_->handle(), GLFW_TRUE);
        if (k.key == GLFW_KEY_F1) show_help_ = !show_help_;
        if (k.key == GLFW_KEY_F3) shaders_.show_editor = !shaders_.show_editor;
        if (k.key == GLFW_KEY_Z || k.key == GLFW_KEY_Y)
            apply_undo_shortcut(k.key == GLFW_KEY_Z ? 'Z' : 'Y', ctrl, shift, params_, panel_, history_);
        if (io.WantTextInput || ctrl) continue;
        if (k.key == GLFW_KEY_F) asked_.reframe = true;
        if (k.key == GLFW_KEY_SPACE) asked_.play = true;  // the timeline (editor_timeline.cpp)
        if (k.key == GLFW_KEY_F2) show_stats_ = !show_stats_;
        groom_key(k.key);  // G, [ ], 1..8 (editor_groom.cpp)
    }
    key_presses_.clear();
}

// A close (the window's button, Ctrl+Q) with unsaved shader edits or look is held
// back while the quit dialog asks; --screenshot runs close without asking.
bool Editor::hold_close() {
    if (quit_confirmed_ || !opts_.screenshot.empty()) return false;
    quit_.shader_files.clear();
    for (const ShaderDocument& d : shaders_.editor.docs)
        if (d.dirty()) quit_.shader_files.push_back(d.name);
    quit_.look_unsaved = !same_look(params_, saved_params_) || groom_.doc.dirty();
    quit_.look_name = presets_.current_name;
    quit_.look_has_file = !presets_.current_path.empty();
    if (quit_.shader_files.empty() && !quit_.look_unsaved) return false;
    glfwSetWindowShouldClose(window_->handle(), GLFW_FALSE);
    if (!quit_.open) {
        // A look from the library is offered to be saved under its own name.
        const std::string& n = presets_.current_name;
        std::snprintf(quit_.new_name, sizeof quit_.new_name, "%s", n == "untitled" ? "" : n.c_str());
        test_event("quit dialog open");
    }
    quit_.open = true;
    return true;
}

}  // namespace furlab::cli
