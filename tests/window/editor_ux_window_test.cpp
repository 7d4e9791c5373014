// editor_ux_window_test.cpp: the editor as an artist meets it, in a real window under
// Xvfb driven with xdotool (issue 17): a layout saved in a big session comes back
// inside a smaller window and stays inside on resize; F12 says which file it wrote;
// the search box filters the parameters; Escape closes the colour picker and a
// context menu; the quit dialog's "Save and quit" saves the look; a killed editor's
// look is offered back on the next start. Every step waits
// for the editor's --test-events lines (tests/window/editor_session.hpp).
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include "assets/image_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

using namespace furlab;
using test::fresh_dir;
using test::read_all;
using test::editor_session;
using test::run_under_xvfb;
namespace fs = std::filesystem;

namespace {

struct Rect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0, w = 0, h = 0;  // the panel, and the window it is in
};

// Every "panel at X0 Y0 X1 Y1 in W x H" line of a log, in order.
std::vector<Rect> panel_lines(const std::string& log) {
    std::vector<Rect> all;
    const std::regex re(R"(furlab-event: panel at (-?\d+) (-?\d+) (-?\d+) (-?\d+) in (\d+) x (\d+))");
    for (std::sregex_iterator it(log.begin(), log.end(), re), end; it != end; ++it) {
        const std::smatch& m = *it;
        all.push_back({std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]), std::stoi(m[5]),
                       std::stoi(m[6])});
    }
    return all;
}

bool inside(const Rect& r) { return r.x0 >= 0 && r.y0 >= 0 && r.x1 <= r.w && r.y1 <= r.h; }

std::string describe(const Rect& r) {
    std::ostringstream s;
    s << r.x0 << "," << r.y0 << " .. " << r.x1 << "," << r.y1 << " in " << r.w << "x" << r.h;
    return s.str();
}

}  // namespace

// After a session at 1280x800 (the panel saved at x=860, 754 px tall), a start at
// 1024x640 brings the panel back inside the window, and a resize keeps it inside.
TEST(EditorWindow, TheLayoutOfABigSessionFitsASmallerWindow) {
    const fs::path dir = fresh_dir("editor-layout");
    ASSERT_EQ(editor_session(dir, "big", "--size 1280x800", "wait_frames 2 || exit 1\n"), 0)
        << read_all(dir / "big.out");
    ASSERT_TRUE(fs::exists(dir / "furlab" / "imgui.ini"));
    ASSERT_EQ(editor_session(dir, "small", "--size 1024x640", R"(wait_frames 2 || exit 1
xdotool search --name '^furlab$' windowsize 900 560
wait_for 'in 900 x 560' || exit 1
wait_frames 2 || exit 1
)"),
              0)
        << read_all(dir / "small.out");
    const std::vector<Rect> panels = panel_lines(read_all(dir / "small.log"));
    ASSERT_GE(panels.size(), 2u) << read_all(dir / "small.log");
    // The saved layout was the big one: the panel's first frame is where it was saved.
    EXPECT_FALSE(inside(panels.front())) << "the test did not start from an off-screen layout: "
                                         << describe(panels.front());
    bool fitted_small = false;
    for (const Rect& r : panels)
        if (r.w == 1024 && r.h == 640 && inside(r)) fitted_small = true;
    EXPECT_TRUE(fitted_small) << "the panel never fitted the 1024x640 window";
    EXPECT_EQ(panels.back().w, 900);
    EXPECT_TRUE(inside(panels.back())) << describe(panels.back());
    fs::remove_all(dir);
}

// F12 and Shift+F12 say the file they wrote, on stderr (and in the status line).
TEST(EditorWindow, F12SaysWhichFileItWrote) {
    const fs::path dir = fresh_dir("editor-f12");
    ASSERT_EQ(editor_session(dir, "f12", "--size 640x480", R"(xdotool mousemove 300 300
xdotool key F12
wait_for 'furlab-event: saved furlab-' || exit 1
xdotool key shift+F12
wait_count 'furlab-event: saved furlab-' 2 || exit 1
)"),
              0)
        << read_all(dir / "f12.out");
    const std::string log = read_all(dir / "f12.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(furlab: saved (furlab-\d{8}-\d{6}(?:-\d+)?\.png) \(preview\))")))
        << log;
    EXPECT_TRUE(fs::exists(dir / m[1].str())) << m[1];
    const std::string preview = m[1].str();
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(furlab: saved (furlab-\d{8}-\d{6}(?:-\d+)?\.png) \(with panel\))")))
        << log;
    // Both within a second: the second picture must not have overwritten the first.
    EXPECT_NE(m[1].str(), preview) << log;
    EXPECT_TRUE(fs::exists(dir / m[1].str())) << m[1];
    fs::remove_all(dir);
}

// Ctrl+F, "wind": only the wind parameters are drawn.
TEST(EditorWindow, TheSearchBoxFiltersTheParameters) {
    const fs::path dir = fresh_dir("editor-search");
    ASSERT_EQ(editor_session(dir, "search", "--size 1280x800", R"(xdotool mousemove 300 300
xdotool key ctrl+f
wait_for 'furlab-event: search box focused' || exit 1
xdotool type --delay 60 wind
wait_for 'furlab-event: search "wind" draws' || exit 1
)"),
              0)
        << read_all(dir / "search.out");
    const std::string log = read_all(dir / "search.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("furlab-event: search \"wind\" draws([^\n]*)"))) << log;
    const std::string drawn = m[1];
    EXPECT_NE(drawn.find(" wind_strength"), std::string::npos) << drawn;
    EXPECT_EQ(drawn.find(" length"), std::string::npos) << drawn;
    EXPECT_EQ(drawn.find(" shells"), std::string::npos) << drawn;
    fs::remove_all(dir);
}

// The search takes either spelling and the shaders' own parameters ("colour" finds the
// colours, the colour map and the shader's Tint); Enter gives the keyboard back, so F
// frames again; Escape in the box clears it (ImGui's own put the old text back).
TEST(EditorWindow, TheSearchFindsEitherSpellingAndEnterAndEscapeLeaveIt) {
    const fs::path dir = fresh_dir("editor-search-keys");
    ASSERT_EQ(editor_session(dir, "keys", "--size 1280x800", R"(xdotool mousemove 300 300
xdotool key ctrl+f
wait_for 'furlab-event: search box focused' || exit 1
xdotool type --delay 60 colour
wait_for 'furlab-event: search "colour" draws' || exit 1
xdotool key Return
wait_for 'furlab-event: search box unfocused' || exit 1
N=$(grep -cF 'furlab-event: view framed' "$LOG")
xdotool key f
wait_count 'furlab-event: view framed' $((N + 1)) || exit 1
xdotool key ctrl+f
wait_count 'furlab-event: search box focused' 2 || exit 1
xdotool key Escape
wait_for 'furlab-event: search "" draws' || exit 1
)"),
              0)
        << read_all(dir / "keys.out");
    const std::string log = read_all(dir / "keys.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("furlab-event: search \"colour\" draws([^\n]*)"))) << log;
    const std::string drawn = m[1].str() + " ";
    for (const char* key : {" root_color ", " tip_color ", " color_map ", " u_tint "})
        EXPECT_NE(drawn.find(key), std::string::npos) << key << " not found by \"colour\":" << drawn;
    EXPECT_EQ(drawn.find(" shells "), std::string::npos) << drawn;
    fs::remove_all(dir);
}

// A click on a colour square opens the picker and a right-click on a slider its menu;
// Escape closes each.
TEST(EditorWindow, EscapeClosesTheColourPickerAndAContextMenu) {
    const fs::path dir = fresh_dir("editor-escape");
    ASSERT_EQ(editor_session(dir, "escape", "--size 1280x800", R"(
at() { grep -o "furlab-event: $1 [a-z_0-9]* at [0-9]* [0-9]*" "$LOG" | awk '$NF < 700 {print $(NF-1), $NF; exit}'; }
read SX SY < <(at swatch)
[ -n "$SY" ] || { echo "no colour square in view"; exit 1; }
xdotool mousemove $SX $SY click 1
wait_for 'furlab-event: popups open 1' || exit 1
xdotool key Escape
wait_for 'furlab-event: popups open 0' || exit 1
read WX WY < <(at widget)
xdotool mousemove $WX $WY click 3
wait_count 'furlab-event: popups open 1' 2 || exit 1
xdotool key Escape
wait_count 'furlab-event: popups open 0' 2 || exit 1
)"),
              0)
        << read_all(dir / "escape.out");
    fs::remove_all(dir);
}

// A library preset with a change, Ctrl+Q, "Save and quit": the look is saved as the
// artist's own preset under the preset's name, and the editor ends.
TEST(EditorWindow, TheQuitDialogsSaveAndQuitSavesTheLook) {
    const fs::path dir = fresh_dir("editor-save-quit");
    const std::string preset = std::string(FURLAB_TEST_SOURCE_DIR) + "/presets/library/two-tone-fox.json";
    ASSERT_EQ(editor_session(dir, "quit", "--size 1280x800 --preset " + preset + " --set length=0.123", R"(
xdotool mousemove 300 300 key ctrl+q
wait_for 'furlab-event: quit dialog save_and_quit at' || exit 1
wait_frames 2 || exit 1
read QX QY < <(grep -o 'quit dialog save_and_quit at [0-9]* [0-9]*' "$LOG" | tail -n 1 | awk '{print $(NF-1), $NF}')
xdotool mousemove $QX $QY click 1
wait_for 'furlab-event: preset saved' || exit 1
)"),
              0)
        << read_all(dir / "quit.out");
    const fs::path saved = dir / "data" / "furlab" / "presets" / "two-tone-fox.json";
    ASSERT_TRUE(fs::exists(saved)) << read_all(dir / "quit.log");
    const std::string text = read_all(saved);
    EXPECT_NE(text.find("\"length\": 0.123"), std::string::npos) << text;
    EXPECT_NE(text.find("Two-tone fox"), std::string::npos) << text;
    // With a thumbnail rendered from the look, as the library's presets have.
    std::string err;
    auto thumb = read_png((dir / "data" / "furlab" / "presets" / "two-tone-fox.png").string(), err);
    ASSERT_TRUE(thumb) << err;
    EXPECT_EQ(thumb->width, 320);
    EXPECT_EQ(thumb->height, 240);
    fs::remove_all(dir);
}

// An edit (a drag on the length, found by the search) is autosaved; the editor is killed (-9, no
// chance to clean up); the next start offers the look back.
TEST(EditorWindow, AKilledEditorsLookIsOfferedBack) {
    const fs::path dir = fresh_dir("editor-killed");
    const fs::path first = dir / "first.log", second = dir / "second.log";
    std::ofstream(dir / "kill.sh") << "cd \"" << dir.string() << "\"\nexport XDG_DATA_HOME=\"" << (dir / "data").string()
                                   << "\"\n"
                                   << test::script_helpers(first) << "\"" << FURLAB_TEST_BINARY
                                   << R"(" --test-events --size 1280x800 2> "$LOG" &
P=$!
wait_for 'furlab-event: ready' || { kill $P; exit 1; }
# The length by the search: unfiltered, it lies below the window's edge.
xdotool mousemove 300 300 key ctrl+f
wait_for 'furlab-event: search box focused' || { kill $P; exit 1; }
xdotool type --delay 60 'fur length'
wait_for 'furlab-event: search "fur length" widgets told' || { kill $P; exit 1; }
read LX LY < <(grep -o 'widget length at [0-9]* [0-9]*' "$LOG" | tail -n 1 | awk '{print $(NF-1), $NF}')
xdotool mousemove $LX $LY mousedown 1
wait_frames 1 || { kill $P; exit 1; }
xdotool mousemove_relative -- 20 0
wait_frames 2 || { kill $P; exit 1; }
xdotool mouseup 1
wait_for 'furlab-event: autosaved' || { kill $P; exit 1; }
kill -9 $P
wait $P
LOG=")" << second.string() << R"("
")" << FURLAB_TEST_BINARY << R"(" --test-events --size 1280x800 2> "$LOG" &
P=$!
wait_for 'furlab-event: restore offered' || { kill $P; exit 1; }
kill $P
wait $P
exit 0
)";
    ASSERT_EQ(run_under_xvfb(dir, "bash " + (dir / "kill.sh").string(), dir / "kill.out"), 0)
        << read_all(dir / "kill.out") << read_all(first) << read_all(second);
    const std::string autosave = read_all(dir / "furlab" / "autosave.json");
    EXPECT_NE(autosave.find("furlab-session"), std::string::npos) << autosave;
    EXPECT_NE(read_all(second).find("restore offered: untitled"), std::string::npos) << read_all(second);
    fs::remove_all(dir);
}
