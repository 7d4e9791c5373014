// editor_window.hpp: the lifetime of what the editor draws in: GLFW, its window with
// an OpenGL 3.3 core context, and the Dear ImGui context with its GLFW and OpenGL 3
// back-ends, created in that order and torn down in reverse by the destructor. Input
// reaches its owner (the Editor) through the window's user pointer: the owner's key
// and character callbacks are put in front of the ImGui back-end's, which stay
// reachable to be fed later (input_queue.hpp). Nothing of the editor's own state.
#pragma once

// No GL header from GLFW: the GL functions come from libepoxy, included where used.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <memory>
#include <string>

namespace furlab::cli {

class EditorWindow {
public:
    // Opens a `width` x `height` window; null with the reason in `error` (no display,
    // no OpenGL 3.3 core context). `imgui_ini` empty: ImGui keeps no settings file.
    static std::unique_ptr<EditorWindow> open(int width, int height, const std::string& imgui_ini,
                                              std::string& error);
    ~EditorWindow();
    EditorWindow(const EditorWindow&) = delete;
    EditorWindow& operator=(const EditorWindow&) = delete;

    GLFWwindow* handle() const { return window_; }

    // Routes the window's input to `owner` (glfwGetWindowUserPointer gives it back in
    // the callbacks): keys, characters and mouse buttons to the given callbacks instead
    // of straight to ImGui, dropped files to `on_drop`. The owner then sets ImGui's
    // mouse buttons itself (ImGui's own button callback is not called).
    void route_input(void* owner, GLFWkeyfun on_key, GLFWcharfun on_char, GLFWmousebuttonfun on_mouse,
                     GLFWdropfun on_drop);
    // ImGui's own key and character callbacks, for the owner to feed.
    void imgui_key(int key, int scancode, int action, int mods) const;
    void imgui_char(unsigned int codepoint) const;

private:
    EditorWindow() = default;
    bool glfw_ = false, imgui_ = false;
    GLFWwindow* window_ = nullptr;
    std::string ini_;  // ImGui keeps a pointer to it
    GLFWkeyfun imgui_on_key_ = nullptr;
    GLFWcharfun imgui_on_char_ = nullptr;
};

}  // namespace furlab::cli
