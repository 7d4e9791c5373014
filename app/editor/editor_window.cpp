// editor_window.cpp: GLFW, the window and the ImGui context, in and out (see header).
#include "app/editor/editor_window.hpp"

#include <epoxy/gl.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

namespace furlab::cli {

std::unique_ptr<EditorWindow> EditorWindow::open(int width, int height, const std::string& imgui_ini,
                                                 std::string& error) {
    std::unique_ptr<EditorWindow> w(new EditorWindow());
    if (!glfwInit()) {
        error = "no display to open the editor on (is DISPLAY set?); "
                "'furlab render --out FILE.png' renders headless";
        return nullptr;
    }
    w->glfw_ = true;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    w->window_ = glfwCreateWindow(width, height, "furlab", nullptr, nullptr);
    if (!w->window_) {
        error = "cannot open an OpenGL 3.3 core window";
        return nullptr;
    }
    glfwMakeContextCurrent(w->window_);
    glfwSwapInterval(1);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    w->imgui_ = true;
    w->ini_ = imgui_ini;
    ImGui::GetIO().IniFilename = w->ini_.empty() ? nullptr : w->ini_.c_str();
    ImGui::StyleColorsDark();
    // Headings and hints drawn "disabled" must still be easy to read on the dark panel.
    ImGui::GetStyle().Colors[ImGuiCol_TextDisabled] = ImVec4(0.68f, 0.68f, 0.70f, 1.0f);
    ImGui_ImplGlfw_InitForOpenGL(w->window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    return w;
}

EditorWindow::~EditorWindow() {
    if (imgui_) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();  // writes imgui.ini
    }
    if (window_) glfwDestroyWindow(window_);
    if (glfw_) glfwTerminate();
}

void EditorWindow::route_input(void* owner, GLFWkeyfun on_key, GLFWcharfun on_char, GLFWmousebuttonfun on_mouse,
                               GLFWdropfun on_drop) {
    glfwSetWindowUserPointer(window_, owner);
    // The back-end installed its callbacks in open(); ours go in front of them.
    imgui_on_key_ = glfwSetKeyCallback(window_, on_key);
    imgui_on_char_ = glfwSetCharCallback(window_, on_char);
    // In place of the back-end's: it only notes a press for its next frame, which the
    // owner's queue does in the keys' order (app/editor/input_queue.hpp).
    glfwSetMouseButtonCallback(window_, on_mouse);
    glfwSetDropCallback(window_, on_drop);
}

void EditorWindow::imgui_key(int key, int scancode, int action, int mods) const {
    if (imgui_on_key_) imgui_on_key_(window_, key, scancode, action, mods);
}

void EditorWindow::imgui_char(unsigned int codepoint) const {
    if (imgui_on_char_) imgui_on_char_(window_, codepoint);
}

}  // namespace furlab::cli
