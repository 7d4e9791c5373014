// input_queue.cpp: key and character events paced to ImGui's frames (see header).
#include "app/editor/input_queue.hpp"

#include <algorithm>
#include <iterator>
#include <vector>

namespace furlab {

void InputQueue::key(int key, int scancode, Action action, int mods) {
    if (action == repeat) return;
    events_.push_back({key_event, key, scancode, action, mods, 0});
}

void InputQueue::character(unsigned int codepoint) { events_.push_back({char_event, 0, 0, 0, 0, codepoint}); }

void InputQueue::pointer_at(double x, double y) {
    pointer_known_ = true;
    pointer_x_ = x;
    pointer_y_ = y;
}

void InputQueue::mouse_button(int button, Action action, double time) {
    if (button < 0 || button >= kButtons || action == repeat) return;
    events_.push_back({mouse_event, button, 0, action, 0, 0, pointer_x_, pointer_y_, time});
}

bool InputQueue::double_clicked(int button) const { return button >= 0 && button < kButtons && doubled_[button]; }

bool InputQueue::mouse_position(double& x, double& y) const {
    if (!placed_) return false;
    x = place_x_;
    y = place_y_;
    return true;
}

bool InputQueue::mouse_down(int button, bool polled) {
    if (button < 0 || button >= kButtons) return polled;
    const bool waiting = std::any_of(events_.begin(), events_.end(),
                                     [&](const Event& e) { return e.kind == mouse_event && e.key == button; });
    if (!waiting && down_[button] && !polled) down_[button] = false;
    return down_[button];
}

int InputQueue::deliver(const KeySink& on_key, const CharSink& on_char) {
    std::vector<int> pressed;    // keys pressed in this batch
    std::vector<int> buttons;    // mouse buttons pressed or let go in this batch
    bool typed = false, clicked = false;
    int delivered = 0;
    placed_ = false;
    std::fill(std::begin(doubled_), std::end(doubled_), false);
    while (!events_.empty()) {
        const Event& e = events_.front();
        if (e.kind == mouse_event) {
            // One change of a button a frame, and never in the frame of characters or
            // an editing key: each must be seen in its own order.
            if (typed || !pressed.empty()) break;
            if (std::find(buttons.begin(), buttons.end(), e.key) != buttons.end()) break;
            buttons.push_back(e.key);
            down_[e.key] = e.action == press;
            placed_ = true;
            place_x_ = e.x;
            place_y_ = e.y;
            clicked = clicked || e.action == press;
            if (e.action == press) {
                double* last = last_press_[e.key];
                const double dx = e.x - last[1], dy = e.y - last[2];
                doubled_[e.key] = had_press_[e.key] && e.time - last[0] <= kDoubleClickTime &&
                                  dx * dx + dy * dy <= kDoubleClickDistance * kDoubleClickDistance;
                // The second press of a double-click starts no new one.
                had_press_[e.key] = !doubled_[e.key];
                last[0] = e.time;
                last[1] = e.x;
                last[2] = e.y;
            }
        } else if (e.kind == char_event) {
            if (!pressed.empty() || clicked) break;
            on_char(e.codepoint);
            typed = true;
        } else {
            if (std::find(pressed.begin(), pressed.end(), e.key) != pressed.end()) break;
            // GLFW_KEY_SPACE .. GLFW_KEY_GRAVE_ACCENT: the keys that type a character.
            const bool typing = e.key >= 32 && e.key <= 96 && !(e.mods & (kModCtrl | kModAlt | kModSuper));
            if (e.action == press && !typing) {
                // A text field drops a frame's characters while Ctrl is down, and
                // handles them before its keys: a key after characters waits, and
                // after a click (which may move the keyboard to another field).
                if (typed || clicked) break;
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
