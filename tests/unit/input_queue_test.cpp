// input_queue_test.cpp: key and character events reach ImGui in order and each key
// press is seen by a frame, however many events arrive between two frames.
#include "app/editor/input_queue.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace furlab;

namespace {

constexpr int kBackspace = 259, kEnd = 269, kCtrlKey = 341, kS = 'S', kA = 'A';

// One frame's delivery, written as text: "+K" press, "-K" release, "'c'" a character.
std::string frame(InputQueue& q) {
    std::string out;
    q.deliver(
        [&](int key, int, int action, int) {
            std::string name = key == kBackspace ? "BS"
                               : key == kCtrlKey ? "Ctrl"
                               : key == kEnd     ? "End"
                                                 : std::string(1, static_cast<char>(key));
            out += (action == InputQueue::press ? "+" : "-") + name + " ";
        },
        [&](unsigned int c) { out += "'" + std::string(1, static_cast<char>(c)) + "' "; });
    return out;
}

// A key pressed and released, with the character it types (0: none), as GLFW
// reports a quick tap.
void tap(InputQueue& q, int key, unsigned character = 0) {
    q.key(key, 0, InputQueue::press, 0);
    if (character) q.character(character);
    q.key(key, 0, InputQueue::release, 0);
}

}  // namespace

TEST(InputQueue, ATapWithinOneFrameIsSeenDownByAFrame) {
    InputQueue q;
    tap(q, kBackspace);
    EXPECT_EQ(frame(q), "+BS ");  // this frame sees it down
    EXPECT_EQ(frame(q), "-BS ");  // and the next one up
    EXPECT_EQ(frame(q), "");
}

TEST(InputQueue, TwoTapsOfOneKeyTakeTwoFrames) {
    InputQueue q;
    for (int i = 0; i < 2; ++i) tap(q, kBackspace);
    EXPECT_EQ(frame(q), "+BS ");
    EXPECT_EQ(frame(q), "-BS +BS ");
    EXPECT_EQ(frame(q), "-BS ");
}

TEST(InputQueue, TypingFlowsAndKeepsItsOrderWithEditingKeys) {
    InputQueue q;
    // "ab", Backspace, "c": a text field handles characters before keys within a
    // frame, so the Backspace waits for the frame after "ab", and "c" for the next.
    for (char c : {'a', 'b'}) tap(q, c - 'a' + kA, static_cast<unsigned>(c));
    tap(q, kBackspace);
    tap(q, 'C', 'c');
    EXPECT_EQ(frame(q), "+A 'a' -A +B 'b' -B ");
    EXPECT_EQ(frame(q), "+BS ");
    EXPECT_EQ(frame(q), "-BS +C 'c' -C ");
    EXPECT_EQ(q.pending(), 0u);
}

TEST(InputQueue, ShortcutsKeepTheirPlaceAfterTyping) {
    InputQueue q;
    q.character('x');
    q.key(kCtrlKey, 0, InputQueue::press, InputQueue::kModCtrl);
    q.key(kS, 0, InputQueue::press, InputQueue::kModCtrl);  // Ctrl+S: held to a frame
    q.key(kS, 0, InputQueue::release, InputQueue::kModCtrl);
    q.key(kCtrlKey, 0, InputQueue::release, 0);
    // Not in the frame of the "x": a text field ignores a frame's characters while
    // Ctrl is down.
    EXPECT_EQ(frame(q), "'x' ");
    EXPECT_EQ(frame(q), "+Ctrl +S ");
    EXPECT_EQ(frame(q), "-S -Ctrl ");
}

TEST(InputQueue, RepeatsAreDroppedAndHeldKeysPassThrough) {
    InputQueue q;
    q.key(kEnd, 0, InputQueue::press, 0);
    for (int i = 0; i < 50; ++i) q.key(kEnd, 0, InputQueue::repeat, 0);
    EXPECT_EQ(q.pending(), 1u) << "ImGui repeats a held key itself";
    EXPECT_EQ(frame(q), "+End ");
    q.key(kEnd, 0, InputQueue::release, 0);  // released in a later frame: delivered at once
    EXPECT_EQ(frame(q), "-End ");
}

// Clicks keep their place among the letters: a click and the name typed after it in
// one frame take two (the click activates the field, then the letters come); letters
// and a click after them take two (the field reads them before the click leaves it).
// A click shorter than a frame is seen down for one.
TEST(InputQueue, ClicksKeepTheirPlaceAmongTheLetters) {
    InputQueue q;
    q.pointer_at(10, 20);
    q.mouse_button(0, InputQueue::press);
    q.pointer_at(10, 20);
    q.mouse_button(0, InputQueue::release);
    q.character('R');
    q.character('u');
    EXPECT_EQ(frame(q), "");
    EXPECT_TRUE(q.mouse_down(0, false)) << "the click is seen, though the button is already up";
    EXPECT_EQ(frame(q), "'R' 'u' ") << "the release, then the letters (after the click's frame)";
    EXPECT_FALSE(q.mouse_down(0, false));
    // Letters, then a click on Save: the letters first.
    q.character('s');
    q.pointer_at(10, 20);
    q.mouse_button(0, InputQueue::press);
    q.pointer_at(10, 20);
    q.mouse_button(0, InputQueue::release);
    EXPECT_EQ(frame(q), "'s' ");
    EXPECT_FALSE(q.mouse_down(0, false)) << "the click waits for the next frame";
    EXPECT_EQ(frame(q), "");
    EXPECT_TRUE(q.mouse_down(0, false));
    EXPECT_EQ(frame(q), "");
    EXPECT_FALSE(q.mouse_down(0, false));
    // A drag: down as long as it is held; a release lost (the focus went) is taken
    // from the polled state once no event of that button waits.
    q.pointer_at(5, 5);
    q.mouse_button(1, InputQueue::press);
    frame(q);
    EXPECT_TRUE(q.mouse_down(1, true));
    frame(q);
    EXPECT_TRUE(q.mouse_down(1, true));
    EXPECT_FALSE(q.mouse_down(1, false));
}

// A click held back a frame is seen where it was made, though the pointer has moved
// on to the next field; frames without a mouse event leave the pointer's own place.
TEST(InputQueue, AClickIsSeenWhereItWasMade) {
    InputQueue q;
    q.pointer_at(982, 284);
    q.mouse_button(0, InputQueue::press);
    q.pointer_at(982, 284);
    q.mouse_button(0, InputQueue::release);
    q.pointer_at(1058, 306);
    q.mouse_button(0, InputQueue::press);
    double x = 0, y = 0;
    frame(q);
    ASSERT_TRUE(q.mouse_position(x, y));
    EXPECT_EQ(x, 982);
    EXPECT_EQ(y, 284);
    frame(q);  // the release, still at the first place
    ASSERT_TRUE(q.mouse_position(x, y));
    EXPECT_EQ(y, 284);
    frame(q);  // the second click, at its own
    ASSERT_TRUE(q.mouse_position(x, y));
    EXPECT_EQ(y, 306);
    frame(q);
    EXPECT_FALSE(q.mouse_position(x, y));
}

// Two presses 0.1 s apart at one place are a double-click however many frames they
// are delivered over; a third is a first again; presses further apart in time or
// place are not.
TEST(InputQueue, ADoubleClickIsToldByTheClicksTimesNotTheFrames) {
    InputQueue q;
    auto click = [&](double t, double x) {
        q.pointer_at(x, 20);
        q.mouse_button(0, InputQueue::press, t);
        q.mouse_button(0, InputQueue::release, t + 0.02);
    };
    click(1.0, 10);
    click(1.1, 11);
    click(1.2, 11);
    std::vector<bool> doubled;
    while (q.pending() > 0) {
        frame(q);
        doubled.push_back(q.double_clicked(0));
    }
    EXPECT_EQ(doubled, (std::vector<bool>{false, false, true, false, false, false}))
        << "press, release, press (the second: a double-click), release, press (a first again), release";
    click(5.0, 10);
    click(5.5, 10);  // too late
    click(5.6, 30);  // too far
    doubled.clear();
    while (q.pending() > 0) {
        frame(q);
        doubled.push_back(q.double_clicked(0));
    }
    EXPECT_EQ(doubled, std::vector<bool>(6, false));
}
