// input_queue.cpp: key and character events paced to ImGui's frames (see header).
#include "app/editor/input_queue.hpp"

#include <algorithm>
#include <vector>

namespace furlab {

void InputQueue::key(int key, int scancode, Action action, int mods) {
    if (action == repeat) return;
    events_.push_back({false, key, scancode, action, mods, 0});
}

void InputQueue::character(unsigned int codepoint) { events_.push_back({true, 0, 0, 0, 0, codepoint}); }

bool InputQueue::mouse_down(int button, bool down) {
    if (button < 0 || button > 2) return down;
    bool shown = down;
    if (held_[button]) {
        shown = true;  // the press held back last frame, seen now
        held_[button] = false;
    } else if (down && !was_down_[button] && (typed_ || !events_.empty())) {
        shown = false;
        held_[button] = true;
    }
    was_down_[button] = shown;
    return shown;
}

int InputQueue::deliver(const KeySink& on_key, const CharSink& on_char) {
    std::vector<int> pressed;
    bool& typed = typed_;
    typed = false;
    int delivered = 0;
    while (!events_.empty()) {
        const Event& e = events_.front();
        if (e.is_char) {
            if (!pressed.empty()) break;
            on_char(e.codepoint);
            typed = true;
        } else {
            if (std::find(pressed.begin(), pressed.end(), e.key) != pressed.end()) break;
            // GLFW_KEY_SPACE .. GLFW_KEY_GRAVE_ACCENT: the keys that type a character.
            const bool typing = e.key >= 32 && e.key <= 96 && !(e.mods & (kModCtrl | kModAlt | kModSuper));
            if (e.action == press && !typing) {
                // A text field drops a frame's characters while Ctrl is down, and
                // handles them before its keys: a key after characters waits.
                if (typed) break;
                pressed.push_back(e.key);
            }
            on_key(e.key, e.scancode, e.action, e.mods);
        }
        events_.pop_front();
        ++delivered;
    }
    return delivered;
}

}  // namespace furlab
