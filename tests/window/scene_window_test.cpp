// scene_window_test.cpp: the scene in the real editor under Xvfb, driven with xdotool.
// Shift+drag turns the model through the look's model_rotation, one undoable edit
// (Ctrl+Z gives back the picture from before), kept in the session, and no unsaved
// change: Ctrl+Q quits without asking. Ctrl+drag places the light, and Shift+right
// drag turns the environment, with the same undo. A model dropped on the window and then a library preset clicked: no "Discard
// unsaved changes?", and the model stays under the preset's look. The script waits
// for the editor's --test-events lines, never for a fixed time.
#include "assets/image_io.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"
#include "tests/window/window_pictures.hpp"

#include <gtest/gtest.h>

#include <regex>

using namespace furlab;
using test::pictures;
using test::shot;
namespace fs = std::filesystem;

namespace {

// A still look on the teapot, whose turns show (the sphere's hardly do). At 640x480
// the panel starts at x 220: the drags are left of it, over the model.
const std::string kArgs = "--size 640x480 --model teapot --set wind_strength=0 --set gravity=0";

// Bash: a drag of `button` with MODIFIER held from (100, 300) by DX, DY in a few
// steps, a frame each.
std::string drag(const std::string& modifier, int dx, int dy, int button = 1) {
    const std::string b = std::to_string(button);
    return "xdotool mousemove 100 300 keydown " + modifier + " mousedown " + b + "\nwait_frames 1 || exit 1\n" +
           "for i in 1 2 3 4; do xdotool mousemove_relative -- " + std::to_string(dx / 4) + " " + std::to_string(dy / 4) +
           "; wait_frames 1 || exit 1; done\nxdotool mouseup " + b + " keyup " + modifier + "\n";
}

// Before the drag, after it, after Ctrl+Z: the first and last alike, the middle not.
void expect_undone(const fs::path& dir, const std::string& log, const char* what) {
    const std::vector<Image> shots = pictures(dir, log);
    ASSERT_EQ(shots.size(), 3u) << log;
    EXPECT_NE(shots[0].rgba, shots[1].rgba) << what << " did not change the picture";
    EXPECT_EQ(shots[0].rgba, shots[2].rgba) << "Ctrl+Z did not undo " << what;
}

}  // namespace

TEST(EditorWindow, ShiftDragTurnsTheModelInTheLookAsOneUndoStep) {
    const fs::path dir = test::fresh_dir("editor-turn");
    ASSERT_EQ(test::editor_session(dir, "turn", kArgs, "wait_frames 2 || exit 1\n" + shot(1) + drag("shift", 80, 0) +
                                                           "wait_for 'furlab-event: model turned to' || exit 1\n"
                                                           "wait_frames 2 || exit 1\n" + shot(2) +
                                                           "xdotool key ctrl+z\nwait_frames 3 || exit 1\n" + shot(3) +
                                                           "xdotool key ctrl+shift+z\nwait_frames 3 || exit 1\n"),
              0)
        << test::read_all(dir / "turn.out");
    const std::string log = test::read_all(dir / "turn.log");
    expect_undone(dir, log, "Shift+drag");
    // Redone before Ctrl+Q, which quit without asking (a turn is no unsaved change to
    // the look), and the session keeps the turn.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(model turned to ([-0-9.e]+),)"))) << log;
    EXPECT_GT(std::abs(std::stod(m[1].str())), 10.0) << "80 pixels turn the model by about 46 degrees";
    const std::string session = test::read_all(dir / "furlab" / "session.json");
    EXPECT_TRUE(std::regex_search(session, std::regex("\"model_rotation\": \\[\\s*" + m[1].str().substr(0, 2))))
        << session;
    EXPECT_EQ(log.find("popups open"), std::string::npos) << "Ctrl+Q asked about the turn: " << log;
    fs::remove_all(dir);
}

TEST(EditorWindow, CtrlDragPlacesTheLightAsOneUndoStep) {
    const fs::path dir = test::fresh_dir("editor-light");
    ASSERT_EQ(test::editor_session(dir, "light", kArgs, "wait_frames 2 || exit 1\n" + shot(1) + drag("ctrl", -60, -120) +
                                                            "wait_for 'furlab-event: light moved to' || exit 1\n"
                                                            "wait_frames 2 || exit 1\n" + shot(2) +
                                                            "xdotool key ctrl+z\nwait_frames 3 || exit 1\n" + shot(3)),
              0)
        << test::read_all(dir / "light.out");
    const std::string log = test::read_all(dir / "light.log");
    expect_undone(dir, log, "Ctrl+drag");
    // Up and to the left of the model's middle: the light comes from the upper left.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(light moved to ([-0-9.e]+),([-0-9.e]+),)"))) << log;
    EXPECT_GT(std::stod(m[2].str()), 0.2) << m[0];
    fs::remove_all(dir);
}

// Shift+right drag turns the environment (as in Marmoset): the light moves across
// the coat, one undoable edit.
TEST(EditorWindow, ShiftRightDragTurnsTheEnvironmentAsOneUndoStep) {
    const fs::path dir = test::fresh_dir("editor-environment");
    ASSERT_EQ(test::editor_session(dir, "env", kArgs + " --set environment=studio --set key_intensity=0",
                                   "wait_frames 2 || exit 1\n" + shot(1) + drag("shift", 120, 0, 3) +
                                       "wait_for 'furlab-event: environment turned to' || exit 1\n"
                                       "wait_frames 2 || exit 1\n" + shot(2) +
                                       "xdotool key ctrl+z\nwait_frames 3 || exit 1\n" + shot(3)),
              0)
        << test::read_all(dir / "env.out");
    const std::string log = test::read_all(dir / "env.log");
    expect_undone(dir, log, "Shift+right drag");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(environment turned to ([-0-9.e]+))"))) << log;
    EXPECT_NEAR(std::stod(m[1].str()), 48.0, 2.0) << "120 pixels turn it by 0.4 degrees each";
    fs::remove_all(dir);
}

// Choosing a model is the scene, not an edit to the look (issue: the next preset
// click asked "Discard unsaved changes?"); the library's preset, grown on the sphere,
// keeps the artist's model.
TEST(EditorWindow, AModelIsNoUnsavedChangeAndAPresetKeepsIt) {
    const fs::path dir = test::fresh_dir("editor-scene");
    test::write_bytes(dir / "torus.obj", test::torus_obj(48, 24, true));
    const std::string lib = std::string(FURLAB_TEST_SOURCE_DIR) + "/presets/library/";
    ASSERT_EQ(test::editor_session(dir, "scene", "--size 1280x800", std::string("wait_for 'furlab-event: presets listed' || exit 1\n\"") +
                                                                         FURLAB_TEST_XDND_DROP + "\" furlab '" +
                                                                         (dir / "torus.obj").string() + R"(' || exit 1
wait_for 'furlab-event: model-loaded torus.obj' || exit 1
wait_frames 2 || exit 1
read VX VY < <(grep -o "furlab-event: preset )" + lib + R"(short-velvet.json at [0-9]* [0-9]*" "$LOG" | awk '{print $(NF-1), $NF}')
xdotool mousemove $VX $VY click 1
wait_for 'furlab-event: preset loaded short-velvet.json' || exit 1
wait_frames 2 || exit 1
)"),
              0)
        << test::read_all(dir / "scene.out");
    const std::string log = test::read_all(dir / "scene.log");
    EXPECT_EQ(log.find("popups open"), std::string::npos) << "a dialog opened: " << log;
    const std::string session = test::read_all(dir / "furlab" / "session.json");
    EXPECT_NE(session.find("torus.obj"), std::string::npos) << "the preset dropped the model: " << session;
    EXPECT_NE(session.find("Short velvet"), std::string::npos) << session;
    fs::remove_all(dir);
}

// A status message wider than the window (here the error of a dropped file with a
// long name) is cut with "..." inside the window, not at its edge; the tooltip has
// the whole of it.
TEST(EditorWindow, AStatusMessageTooLongForTheWindowIsCut) {
    const fs::path dir = test::fresh_dir("editor-status");
    const fs::path bad = dir / (std::string(120, 'x') + " broken.obj");
    test::write_bytes(bad, "v 0 0 0\nf 1 2 3\n");
    ASSERT_EQ(test::editor_session(dir, "status", "--size 640x480", std::string("wait_frames 2 || exit 1\n\"") +
                                                                        FURLAB_TEST_XDND_DROP + "\" furlab '" +
                                                                        bad.string() + R"(' || exit 1
wait_for 'furlab-event: status cut to' || exit 1
)"),
              0)
        << test::read_all(dir / "status.out");
    const std::string log = test::read_all(dir / "status.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(status cut to (\d+) of (\d+) bytes)"))) << log;
    EXPECT_LT(std::stoi(m[1].str()), std::stoi(m[2].str()));
    EXPECT_GT(std::stoi(m[1].str()), 40) << "640 pixels hold more than 40 characters";
    fs::remove_all(dir);
}
