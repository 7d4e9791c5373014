// input_queue.hpp: keyboard events handed to ImGui at the pace it can see them.
// ImGui 1.86 reads keys as a state sampled once a frame, so on a software rasteriser
// at a few frames a second a quick tap (press and release between two frames) never
// reaches a text field: Backspace, the arrows, Ctrl+Z were lost while typed
// characters (which ImGui queues) arrived, out of order with them. Every key and
// character event goes through this queue instead; before each frame, events are
// delivered in order until one would hide an earlier one from that frame: a second
// event of a key already pressed in this batch, or characters and a key press in one
// frame (a text field handles the frame's characters before its keys, and drops them
// all while Ctrl is down). The rest waits for the next frame. Plain typing is not slowed: the press of a printable key without
// Ctrl, Alt or Super does nothing in a text field (its character does), so it is not
// held to a frame. Key repeats are dropped: ImGui repeats held keys itself. The
// app's own shortcuts are read from the delivered presses, so they keep their place
// in the order too (Ctrl+S after typing saves what was typed). Mouse buttons go
// through it too, in their place among the keys: a click and the characters typed
// after it in one frame would reach a text field before the click activates it (the
// first letters of a name lost, an "f" framing the view), and characters typed before
// a click in one frame would be dropped by the field the click leaves (the last
// letters lost); each waits for the next frame instead. ImGui then reads the buttons
// as this queue says (mouse_down), not as the backend polled them, so a click shorter
// than a frame is seen down for one, and at the place it was made (mouse_position):
// a click held back a frame while the pointer moved on would otherwise land where the
// pointer is now (a name typed into the description field below it). A double-click
// is told by the presses' own times (when they reached the app), not by the frames
// they are delivered in: ImGui 1.86 times it in frames, so at a few frames a second
// the two presses, a frame or two apart, were more than its 0.3 s apart.
// No GLFW or ImGui here: the app passes the sinks (the backend's callbacks).
#pragma once

#include <deque>
#include <functional>

namespace furlab {

class InputQueue {
public:
    enum Action { release = 0, press = 1, repeat = 2 };  // GLFW's values
    static constexpr int kModCtrl = 0x2, kModAlt = 0x4, kModSuper = 0x8;  // GLFW's bits
    void key(int key, int scancode, Action action, int mods);
    void character(unsigned int codepoint);
    // The pointer's moves, in the events' order (the place a button event is given),
    // and the buttons. X11's glfwGetCursorPos asks the server where the pointer is
    // now, which is past a click still waiting in the event queue.
    void pointer_at(double x, double y);
    bool knows_pointer() const { return pointer_known_; }
    // `time`: when the event came (seconds, any clock that only goes forward).
    void mouse_button(int button, Action action, double time = 0.0);

    using KeySink = std::function<void(int key, int scancode, int action, int mods)>;
    using CharSink = std::function<void(unsigned int codepoint)>;
    // Delivers what this frame can see; returns the number of events delivered.
    int deliver(const KeySink& on_key, const CharSink& on_char);
    size_t pending() const { return events_.size(); }
    // Whether mouse button `button` (0..4) is down as the events delivered so far say;
    // `polled` (the backend's state) is taken instead when no event of that button
    // waits, so that a release lost with the window's focus cannot hold it down.
    bool mouse_down(int button, bool polled);
    // Where the last mouse event the last deliver() gave was made; false when it gave
    // none (the pointer's own position is then the one to use).
    bool mouse_position(double& x, double& y) const;
    // Whether the last deliver() gave a press of `button` that is the second of a
    // double-click: within 0.3 s and 6 pixels of the press before it (a third press is
    // a first again).
    bool double_clicked(int button) const;
    static constexpr double kDoubleClickTime = 0.3, kDoubleClickDistance = 6.0;

private:
    enum Kind { key_event, char_event, mouse_event };
    struct Event {
        Kind kind;
        int key, scancode, action, mods;  // a mouse event's button is `key`
        unsigned int codepoint;
        double x = 0, y = 0;  // a mouse event's place
        double time = 0;      // a mouse event's time
    };
    static constexpr int kButtons = 5;
    std::deque<Event> events_;
    bool down_[kButtons] = {};
    bool doubled_[kButtons] = {};       // the last deliver()'s press made a double-click
    double last_press_[kButtons][3] = {};  // time, x, y of the last first press
    bool had_press_[kButtons] = {};
    bool placed_ = false;  // the last deliver() gave a mouse event, at place_x_, place_y_
    double place_x_ = 0, place_y_ = 0;
    bool pointer_known_ = false;
    double pointer_x_ = 0, pointer_y_ = 0;
};

}  // namespace furlab
