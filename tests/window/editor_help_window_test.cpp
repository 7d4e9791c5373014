// editor_help_window_test.cpp: the editor's help, presets and camera in a real window
// under Xvfb driven with xdotool (the usability issue's later items): F1 and the
// panel's "?" open the help and Escape and F1 close it; the model is chosen at the top
// of the panel and the Stats window starts closed; a preset's tooltip; fur grown past
// the view is said; Save As keeps a typed description; a pan moves the model as far as
// the pointer. Every step waits for the editor's --test-events lines
// (tests/window/editor_session.hpp), never a fixed time.
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include "assets/image_io.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

using namespace furlab;
using test::fresh_dir;
using test::read_all;
using test::editor_session;
namespace fs = std::filesystem;

// F1 opens the help (Shift+F12 then shows it in the window's picture), Escape closes
// it; the "?" button opens it again and F1 closes it.
TEST(EditorWindow, F1AndTheQuestionMarkOpenTheHelpEscapeAndF1CloseIt) {
    const fs::path dir = fresh_dir("editor-help");
    ASSERT_EQ(editor_session(dir, "help", "--size 1280x800", R"(xdotool mousemove 300 300
xdotool key F1
wait_for 'furlab-event: help open' || exit 1
wait_frames 2 || exit 1
xdotool key shift+F12
wait_for 'furlab-event: saved furlab-' || exit 1
xdotool key Escape
wait_for 'furlab-event: help closed' || exit 1
read HX HY < <(grep -o 'help button at [0-9]* [0-9]*' "$LOG" | awk '{print $(NF-1), $NF}')
xdotool mousemove $HX $HY click 1
wait_count 'furlab-event: help open' 2 || exit 1
xdotool mousemove 300 300 key F1
wait_count 'furlab-event: help closed' 2 || exit 1
)"),
              0)
        << read_all(dir / "help.out");
    const std::string log = read_all(dir / "help.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(furlab: saved (furlab-\d{8}-\d{6}(?:-\d+)?\.png) \(with panel\))")))
        << log;
    EXPECT_TRUE(fs::exists(dir / m[1].str()));
    fs::remove_all(dir);
}

namespace {
// "NAME at X Y" of the log's first such line: the centre of a widget, an entry.
bool position(const std::string& log, const std::string& name, int& x, int& y) {
    std::smatch m;
    if (!std::regex_search(log, m, std::regex("furlab-event: " + name + " at (-?\\d+) (-?\\d+)"))) return false;
    x = std::stoi(m[1]);
    y = std::stoi(m[2]);
    return true;
}
}  // namespace

// At the first start (a fresh config folder), at both sizes, the model is chosen at the
// top of the panel, above the preset list (which arrives off the frame loop and is
// then said), and the Stats window is closed, leaving the framed model alone; F2
// opens it.
TEST(EditorWindow, TheModelIsChosenAtTheTopAndTheStatsStartClosed) {
    for (const char* size : {"1280x800", "1024x640"}) {
        const fs::path dir = fresh_dir("editor-top");
        ASSERT_EQ(editor_session(dir, "top", std::string("--size ") + size, R"(xdotool mousemove 200 300
wait_for 'furlab-event: presets listed' || exit 1
xdotool key F2
wait_for 'furlab-event: stats at' || exit 1
)"),
                  0)
            << read_all(dir / "top.out");
        const std::string log = read_all(dir / "top.log");
        int mx = 0, my = 0, px = 0, py = 0, lx = 0, ly = 0;
        ASSERT_TRUE(position(log, "widget model", mx, my)) << log;
        ASSERT_TRUE(position(log, "widget length", lx, ly)) << log;
        const std::string velvet = std::string(FURLAB_TEST_SOURCE_DIR) + "/presets/library/short-velvet.json";
        ASSERT_TRUE(position(log, "preset " + velvet, px, py)) << log;
        EXPECT_LT(my, py) << size << ": the model is below the presets";
        EXPECT_LT(my, ly) << size;
        EXPECT_LT(my, 200) << size << ": the model is not near the top";
        EXPECT_NE(log.find("furlab-event: stats closed"), std::string::npos) << log;
        EXPECT_LT(log.find("furlab-event: stats closed"), log.find("furlab-event: stats at")) << log;
        // Every library preset is listed (counted from the folder, so a new look does not
        // break the test).
        size_t shipped = 0;
        for (const auto& e : fs::directory_iterator(fs::path(FURLAB_TEST_SOURCE_DIR) / "presets" / "library"))
            shipped += e.path().extension() == ".json";
        EXPECT_NE(log.find("furlab-event: presets listed " + std::to_string(shipped)), std::string::npos) << log;
        fs::remove_all(dir);
    }
}

// The pointer on a library preset shows its tooltip (description and thumbnail); a
// click on a preset with much longer fur than the framing's says the fur reaches past
// the view, and F (reframing) says it is inside again.
TEST(EditorWindow, APresetsTooltipAndFurPastTheView) {
    const fs::path dir = fresh_dir("editor-preset-hover");
    const std::string lib = std::string(FURLAB_TEST_SOURCE_DIR) + "/presets/library/";
    ASSERT_EQ(editor_session(dir, "hover", "--size 1280x800", R"(wait_for 'furlab-event: presets listed' || exit 1
at() { grep -o "furlab-event: preset $1 at [0-9]* [0-9]*" "$LOG" | awk '{print $(NF-1), $NF}'; }
read VX VY < <(at ')" + lib + R"(short-velvet.json')
xdotool mousemove $VX $VY
wait_for 'furlab-event: preset tooltip )" + lib + R"(short-velvet.json' || exit 1
read SX SY < <(at ')" + lib + R"(long-shaggy.json')
xdotool mousemove $SX $SY click 1
wait_for 'furlab-event: fur past view' || exit 1
xdotool mousemove 300 400 key f
wait_for 'furlab-event: fur inside view' || exit 1
)"),
              0)
        << read_all(dir / "hover.out");
    const std::string log = read_all(dir / "hover.log");
    EXPECT_LT(log.find("fur past view"), log.find("fur inside view")) << log;
    fs::remove_all(dir);
}

// Save As with a name and a description typed into the panel: the preset file keeps
// the description, the list shows the new preset, and its tooltip opens on it.
TEST(EditorWindow, SaveAsKeepsTheDescriptionTypedForTheTooltip) {
    const fs::path dir = fresh_dir("editor-description");
    const std::string file = (dir / "data" / "furlab" / "presets" / "russet-fox.json").string();
    ASSERT_EQ(editor_session(dir, "describe", "--size 1280x800", R"(wait_for 'furlab-event: presets listed' || exit 1
at() { grep -o "furlab-event: preset $1 at [0-9]* [0-9]*" "$LOG" | tail -n 1 | awk '{print $(NF-1), $NF}'; }
read NX NY < <(at 'widget save_as_name')
xdotool mousemove $NX $NY click 1
xdotool type --delay 30 'Russet fox'
read DX DY < <(at 'widget description')
xdotool mousemove $DX $DY click 1
xdotool type --delay 30 'Dense russet coat, dark roots'
read SX SY < <(at 'widget save_as')
xdotool mousemove $SX $SY click 1
wait_for 'furlab-event: preset saved )" + file + R"(' || exit 1
wait_for 'furlab-event: preset )" + file + R"( at' || exit 1
read PX PY < <(at ')" + file + R"(')
xdotool mousemove $PX $PY
wait_for 'furlab-event: preset tooltip )" + file + R"(' || exit 1
)"),
              0)
        << read_all(dir / "describe.out");
    const std::string saved = read_all(file);
    EXPECT_NE(saved.find("\"description\": \"Dense russet coat, dark roots\""), std::string::npos) << saved;
    EXPECT_NE(saved.find("\"name\": \"Russet fox\""), std::string::npos) << saved;
    fs::remove_all(dir);
}

namespace {
// The centre of the pixels of `img` that differ from its top left corner's colour.
bool model_centre(const Image& img, float& cx, float& cy) {
    const uint8_t* bg = img.at(0, 0);
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = img.at(x, y);
            if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) < 60) continue;
            sx += x;
            sy += y;
            ++n;
        }
    if (n < 1000) return false;
    cx = static_cast<float>(sx / n);
    cy = static_cast<float>(sy / n);
    return true;
}
}  // namespace

// A right-drag of 150 px to the right moves the model 150 px (the point under the
// cursor stays under it), in F12's pictures of the preview before and after.
TEST(EditorWindow, APanMovesTheModelAsFarAsThePointer) {
    const fs::path dir = fresh_dir("editor-pan");
    // A still look: wind would move the fur, and so the picture's centre, between them.
    ASSERT_EQ(editor_session(dir, "pan", "--size 1280x800 --set wind_strength=0 --set gravity=0", R"(xdotool mousemove 300 400
xdotool key F12
wait_for 'furlab-event: saved furlab-' || exit 1
wait_editor_seconds 1.1 || exit 1
xdotool mousedown 3
wait_frames 1 || exit 1
for i in $(seq 1 15); do xdotool mousemove_relative 10 0; wait_frames 1 || exit 1; done
xdotool mouseup 3
wait_frames 2 || exit 1
xdotool key F12
wait_count 'furlab-event: saved furlab-' 2 || exit 1
)"),
              0)
        << read_all(dir / "pan.out");
    const std::string log = read_all(dir / "pan.log");
    std::vector<std::string> shots;
    const std::regex re(R"(furlab-event: saved (furlab-\d{8}-\d{6}(?:-\d+)?\.png))");
    for (std::sregex_iterator it(log.begin(), log.end(), re), end; it != end; ++it) shots.push_back((*it)[1]);
    ASSERT_EQ(shots.size(), 2u) << log;
    ASSERT_NE(shots[0], shots[1]);
    std::string err;
    auto before = read_png((dir / shots[0]).string(), err), after = read_png((dir / shots[1]).string(), err);
    ASSERT_TRUE(before && after) << err;
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    ASSERT_TRUE(model_centre(*before, x0, y0));
    ASSERT_TRUE(model_centre(*after, x1, y1));
    // The point at the target's depth moves exactly 150 px (tests/unit/camera_test);
    // the picture of the ball moves a little more, as its near side is nearer (about
    // 175 px here). The old pan (0.0015 x distance a pixel) moved that point 1.4
    // times as far, past this range.
    EXPECT_GT(x1 - x0, 140.0f) << "the model moved " << x1 - x0 << " px for a 150 px drag";
    EXPECT_LT(x1 - x0, 195.0f) << "the model moved " << x1 - x0 << " px for a 150 px drag";
    EXPECT_NEAR(y1 - y0, 0.0f, 10.0f);
    fs::remove_all(dir);
}
