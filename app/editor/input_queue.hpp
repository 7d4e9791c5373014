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
// in the order too (Ctrl+S after typing saves what was typed). Mouse presses are
// paced too (mouse_down): a click in the frame that types characters would take the
// text field's focus before the field reads them, and the last letters typed before
// a quick click on Save were lost.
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

    using KeySink = std::function<void(int key, int scancode, int action, int mods)>;
    using CharSink = std::function<void(unsigned int codepoint)>;
    // Delivers what this frame can see; returns the number of events delivered.
    int deliver(const KeySink& on_key, const CharSink& on_char);
    size_t pending() const { return events_.size(); }
    // What mouse button `button` (0..2) should look like to ImGui this frame, given the
    // backend's `down`, after deliver(): a press while this frame delivered characters
    // (or some still wait) is held for a frame, and is seen then even if the button was
    // let go meanwhile (xdotool's clicks are that short).
    bool mouse_down(int button, bool down);

private:
    struct Event {
        bool is_char;
        int key, scancode, action, mods;
        unsigned int codepoint;
    };
    std::deque<Event> events_;
    bool typed_ = false;  // the last deliver() gave characters
    bool held_[3] = {}, was_down_[3] = {};
};

}  // namespace furlab
