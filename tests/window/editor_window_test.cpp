// editor_window_test.cpp: the real editor in a real window under Xvfb: `furlab
// --screenshot` draws a few frames and saves the window, and the picture must hold
// both the panel and fur. Also: with no display the editor says so and exits 1; and
// the in-app shader editor, driven with real key presses, saves and reloads once.
// Scripts that drive the window wait for the editor's --test-events lines before each
// step, never for a fixed time, so a loaded machine makes them slower, not flaky.
#include "assets/image_io.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace furlab;
using test::fresh_dir;
using test::read_all;
using test::run;
using test::run_under_xvfb;
using test::luma;
using test::script_helpers;
using test::session_script;
namespace fs = std::filesystem;

TEST(EditorWindow, ScreenshotShowsPanelAndFur) {
    const fs::path dir = fresh_dir("editor");
    fs::path shot = dir / "editor.png";
    ASSERT_EQ(run_under_xvfb(dir, std::string(FURLAB_TEST_BINARY) + " --screenshot " + shot.string() + " --frames 4",
                             dir / "log.txt"),
              0)
        << std::ifstream(dir / "log.txt").rdbuf();
    std::string err;
    auto img = read_png(shot.string(), err);
    ASSERT_TRUE(img) << err;
    EXPECT_EQ(img->width, 1280);
    EXPECT_EQ(img->height, 800);

    // The panel (right side): ImGui's blue headers and light text on a dark window.
    int header = 0, text = 0;
    for (int y = 0; y < img->height; ++y)
        for (int x = img->width - 420; x < img->width; ++x) {
            const uint8_t* p = img->at(x, y);
            if (p[2] > 100 && p[2] > p[0] + 40) ++header;
            if (luma(p) > 200) ++text;
        }
    EXPECT_GT(header, 2000) << "no panel headers";
    EXPECT_GT(text, 2000) << "no panel text";

    // The fur (left and middle): warm colours with strand-scale detail.
    int fur = 0;
    double detail = 0;
    for (int y = 200; y < 600; ++y)
        for (int x = 300; x < 800; ++x) {
            const uint8_t* p = img->at(x, y);
            if (p[0] > p[2] + 10 && luma(p) > 40) {
                ++fur;
                detail += std::abs(luma(p) - luma(img->at(x + 1, y)));
            }
        }
    EXPECT_GT(fur, 50000) << "no fur in the preview";
    EXPECT_GT(detail / std::max(fur, 1), 3.0) << "the fur has no strands";
    // The model sits in the middle of what the panel (x 860..1270 at this size)
    // leaves free, not in the middle of the window, half under the panel.
    double sum_x = 0;
    int count = 0;
    for (int y = 0; y < img->height; ++y)
        for (int x = 0; x < 860; ++x) {
            const uint8_t* p = img->at(x, y);
            if (p[0] > p[2] + 10 && luma(p) > 40) {
                sum_x += x;
                ++count;
            }
        }
    ASSERT_GT(count, 0);
    EXPECT_NEAR(sum_x / count, 430.0, 30.0) << "the model is not centred in the free part of the window";
    // The editor kept its settings in the config folder, not the working directory.
    EXPECT_TRUE(fs::exists(dir / "furlab" / "imgui.ini"));
    fs::remove_all(dir);
}

TEST(EditorWindow, NoDisplayIsOneClearLine) {
    std::string log = (fs::temp_directory_path() / ("furlab-nodisplay-" + std::to_string(::getpid()))).string();
    int rc = run("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(FURLAB_TEST_BINARY) + " 2> " + log);
    EXPECT_EQ(rc, 1);
    const std::string all = read_all(log);
    EXPECT_NE(all.find("no display"), std::string::npos) << all;
    EXPECT_NE(all.find("furlab render"), std::string::npos) << all;
    fs::remove(log);
}

// The in-app shader editor as an artist uses it, in the real editor under Xvfb with
// real key presses (xdotool): type a broken line at the end of lighting.glsl, Ctrl+S,
// see the error on that line; fix it, Ctrl+S, see the shaders reload, once.
TEST(EditorWindow, InAppShaderEditorSavesThroughTheReloadOnce) {
    const fs::path dir = fresh_dir("editor-edit");
    fs::copy(FURLAB_TEST_SHADER_DIR, dir / "shaders");
    const fs::path file = dir / "shaders" / "lighting.glsl";
    int lines = 0;
    {
        std::ifstream in(file);
        for (std::string l; std::getline(in, l);) ++lines;
    }
    const fs::path log = dir / "log.txt";
    std::ofstream(dir / "session.sh") << script_helpers(log) << "\"" << FURLAB_TEST_BINARY << "\" --shaders \""
                                      << (dir / "shaders").string() << R"(" --edit lighting.glsl \
  --size 1000x700 --test-events 2> "$LOG" &
P=$!
wait_for 'furlab-event: ready' || { kill $P; exit 1; }
# Into the code area (no window manager: the keyboard follows the pointer).
C=$(grep -m1 'furlab-event: shader code at' "$LOG" | sed 's/.* at //')
xdotool mousemove $C click 1
wait_for 'furlab-event: shader editor focused' || { kill $P; exit 1; }
xdotool key ctrl+End
xdotool type --delay 40 'float furlab_typed = ;'
xdotool key ctrl+s
wait_for 'lighting.glsl:' || { kill $P; exit 1; }
xdotool key BackSpace
xdotool type --delay 40 '1.0;'
xdotool key ctrl+s
wait_for 'shaders reloaded' || { kill $P; exit 1; }
# A second reload of the same save would show up within 3 s of the editor's frames
# (its watch polls the folder every second as a safety net beside inotify).
wait_editor_seconds 3 || { kill $P; exit 1; }
# An edit not saved (the third time the file has unsaved edits), then Ctrl+Q: the
# editor asks instead of quitting.
xdotool type --delay 40 ' // not saved'
wait_count 'furlab-event: shader lighting.glsl has unsaved edits' 3 || { kill $P; exit 1; }
xdotool key ctrl+q
wait_for 'furlab-event: quit dialog open' || { echo "quit with unsaved edits without asking"; kill $P; exit 1; }
kill -0 $P 2> /dev/null || { echo "quit with unsaved edits without asking"; exit 1; }
kill $P
wait $P
exit 0
)";
    int rc = run_under_xvfb(dir, "bash " + (dir / "session.sh").string(), dir / "out.txt");
    const std::string text = read_all(log);
    ASSERT_EQ(rc, 0) << std::ifstream(dir / "out.txt").rdbuf() << "\n" << text;
    // The broken line is reported where it was typed: one past the file's last line.
    EXPECT_NE(text.find(file.string() + ":" + std::to_string(lines + 1) + ": error"), std::string::npos) << text;
    // The fix is on disk, and its save reloaded the shaders exactly once.
    const std::string saved = read_all(file);
    EXPECT_NE(saved.find("float furlab_typed = 1.0;"), std::string::npos) << saved;
    EXPECT_EQ(saved.find("// not saved"), std::string::npos) << "an edit was saved without Ctrl+S";
    size_t reloads = 0;
    for (size_t at = text.find("shaders reloaded"); at != std::string::npos; at = text.find("shaders reloaded", at + 1))
        ++reloads;
    EXPECT_EQ(reloads, 1u) << text;
    EXPECT_NE(text.find("from the save to the first frame"), std::string::npos) << text;
    for (const auto& e : fs::directory_iterator(dir / "shaders"))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left " << e.path();
    fs::remove_all(dir);
}

TEST(EditorWindow, CtrlQWithNothingUnsavedQuits) {
    const fs::path dir = fresh_dir("editor-quit");
    std::ofstream(dir / "session.sh") << session_script(dir / "log.txt", "--size 640x480", "xdotool mousemove 300 300\n");
    EXPECT_EQ(run_under_xvfb(dir, "bash " + (dir / "session.sh").string(), dir / "out.txt"), 0) << std::ifstream(dir / "out.txt").rdbuf();
    fs::remove_all(dir);
}

// A still look (no wind) is drawn once and shown until something changes; one that
// moves with time is drawn every frame. The still one's screenshot must still show it.
TEST(EditorWindow, StillLookIsDrawnOnceAndAWindyOneEveryFrame) {
    const fs::path dir = fresh_dir("editor-still");
    auto session = [&](const std::string& wind, const std::string& name) {
        const fs::path log = dir / (name + ".txt");
        EXPECT_EQ(run_under_xvfb(dir, std::string(FURLAB_TEST_BINARY) + " --size 640x480 --set gravity=0 --set wind_strength=" +
                                          wind + " --frames 6 --screenshot " + (dir / (name + ".png")).string(),
                                 log),
                  0);
        return read_all(log);
    };
    const std::string still = session("0", "still"), windy = session("0.6", "windy");
    EXPECT_NE(still.find("6 frames, the preview drawn 1 time"), std::string::npos) << still;
    EXPECT_NE(windy.find("6 frames, the preview drawn 6 times"), std::string::npos) << windy;
    std::string err;
    auto img = read_png((dir / "still.png").string(), err);
    ASSERT_TRUE(img) << err;
    int fur = 0;
    for (int y = 0; y < img->height; ++y)
        for (int x = 0; x < img->width / 2; ++x) {
            const uint8_t* p = img->at(x, y);
            if (p[0] > p[2] + 10 && luma(p) > 40) ++fur;
        }
    EXPECT_GT(fur, 10000) << "the still look's last frame shows no fur";
    fs::remove_all(dir);
}

// Orbiting with the mouse on a renderer whose full frames miss the budget (llvmpipe:
// about 300 ms at 1280x800) draws the preview smaller until the drag ends, and says
// so once.
TEST(EditorWindow, DraggingOnASlowRendererDrawsASmallerPreview) {
    const fs::path dir = fresh_dir("editor-scale");
    // Each step of the drag waits for a frame, so the drag spans frames however slow.
    std::ofstream(dir / "session.sh") << session_script(dir / "log.txt", "--size 1280x800", R"(
xdotool mousemove 400 400 mousedown 1
wait_frames 2 || exit 1
for i in $(seq 1 30); do xdotool mousemove_relative 4 0; wait_frames 1 || exit 1; done
xdotool mouseup 1
wait_frames 2 || exit 1
)");
    EXPECT_EQ(run_under_xvfb(dir, "bash " + (dir / "session.sh").string(), dir / "out.txt"), 0)
        << std::ifstream(dir / "out.txt").rdbuf();
    const std::string text = read_all(dir / "out.txt");
    EXPECT_NE(text.find("the preview is drawn at"), std::string::npos) << text;
    EXPECT_EQ(text.find("the preview is drawn at"), text.rfind("the preview is drawn at")) << "said more than once";
    fs::remove_all(dir);
}

// A shader folder broken while furlab was closed: the editor starts anyway on the
// last good copy of it (kept by the previous run), with the error in view; with no
// copy (a fresh config folder) it says the shaders do not build and exits 1.
TEST(EditorWindow, BrokenShadersAtStartDrawWithTheLastGoodCopy) {
    const fs::path dir = fresh_dir("editor-snapshot");
    fs::copy(FURLAB_TEST_SHADER_DIR, dir / "shaders");
    auto editor = [&](const std::string& config, const std::string& shot) {
        return run_under_xvfb(dir / config,
                              std::string(FURLAB_TEST_BINARY) + " --shaders " + (dir / "shaders").string() +
                                  " --screenshot " + (dir / shot).string() + " --frames 2",
                              dir / "log.txt");
    };
    auto log = [&] { return read_all(dir / "log.txt"); };
    ASSERT_EQ(editor("config", "good.png"), 0) << log();  // keeps the copy
    {
        std::string text = read_all(dir / "shaders" / "shell.frag");
        const std::string line = "    frag_color = vec4(color, alpha);";
        ASSERT_NE(text.find(line), std::string::npos);
        text.replace(text.find(line), line.size(), "    frag_color = vec4(color, alpha) oops;");
        std::ofstream(dir / "shaders" / "shell.frag", std::ios::trunc) << text;
    }
    EXPECT_EQ(editor("config", "broken.png"), 0) << log();
    const std::string broken = log();
    EXPECT_NE(broken.find((dir / "shaders" / "shell.frag").string() + ":"), std::string::npos) << broken;
    EXPECT_NE(broken.find("drawing with the last good copy"), std::string::npos) << broken;
    std::string err;
    auto img = read_png((dir / "broken.png").string(), err);
    ASSERT_TRUE(img) << err;
    int fur = 0;
    for (int y = 0; y < img->height; y += 2)
        for (int x = 0; x < img->width; x += 2) {
            const uint8_t* p = img->at(x, y);
            if (p[0] > p[2] + 10 && luma(p) > 40) ++fur;
        }
    EXPECT_GT(fur, 5000) << "the last good shaders draw the fur";

    EXPECT_EQ(editor("fresh-config", "never.png"), 1) << log();
    EXPECT_NE(log().find("do not build"), std::string::npos) << log();
    fs::remove_all(dir);
}

// A window.json that cannot be used (here a size that is not a number) is the
// default size with one warning naming the file; it used to abort the editor.
TEST(EditorWindow, BadWindowConfigIsOneWarningNotAnAbort) {
    const fs::path dir = fresh_dir("editor-bad-config");
    fs::create_directories(dir / "furlab");
    const fs::path config = dir / "furlab" / "window.json";
    std::ofstream(config) << R"({"width":"huge"})";
    const fs::path shot = dir / "shot.png", log = dir / "log.txt";
    ASSERT_EQ(run_under_xvfb(dir, std::string(FURLAB_TEST_BINARY) + " --screenshot " + shot.string() + " --frames 2", log),
              0)
        << read_all(log);
    const std::string text = read_all(log);
    const std::string warning = "furlab: warning: " + config.string();
    EXPECT_NE(text.find(warning), std::string::npos) << text;
    EXPECT_EQ(text.find(warning), text.rfind(warning)) << "warned more than once: " << text;
    std::string err;
    auto img = read_png(shot.string(), err);
    ASSERT_TRUE(img) << err;
    EXPECT_EQ(img->width, 1280);
    EXPECT_EQ(img->height, 800);
    fs::remove_all(dir);
}
