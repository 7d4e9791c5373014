// motion_window_test.cpp: the fur's inertia in the editor: Shift+drag turns the model
// and, with inertia 1, the preview right after the drag (the fur lagging) differs
// from the same view once the lag has settled (which is the rigid fur's frame). The
// editor says "motion lagging" and "motion settled" with --test-events; the script
// waits for those, never for a fixed time.
#include "assets/image_io.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include <gtest/gtest.h>

#include <regex>

using namespace furlab;
namespace fs = std::filesystem;

TEST(EditorWindow, ShiftDragTurnsTheModelAndTheFurLags) {
    const fs::path dir = test::fresh_dir("editor-motion");
    // Still air (no wind) so that only the lag can change the picture.
    const std::string args = "--size 640x480 --model teapot --set inertia=1 --set wind_strength=0";
    ASSERT_EQ(test::editor_session(dir, "motion", args, R"(xdotool mousemove 200 240
xdotool keydown shift mousedown 1
for i in $(seq 1 12); do xdotool mousemove_relative 12 0; wait_frames 1 || exit 1; done
xdotool mouseup 1 keyup shift
wait_for 'furlab-event: motion lagging' || exit 1
xdotool key F12
wait_for 'furlab-event: saved furlab-' || exit 1
wait_for 'furlab-event: motion settled' || exit 1
wait_editor_seconds 1.1 || exit 1
xdotool key F12
wait_count 'furlab-event: saved furlab-' 2 || exit 1
)"),
              0)
        << test::read_all(dir / "motion.out");
    const std::string log = test::read_all(dir / "motion.log");
    // The first picture was taken while the fur lagged, the second after it settled.
    const size_t first = log.find("furlab-event: saved furlab-"), settled = log.find("furlab-event: motion settled");
    ASSERT_NE(first, std::string::npos);
    ASSERT_NE(settled, std::string::npos);
    ASSERT_LT(first, settled) << "the fur settled before the first picture; drag further";
    std::vector<std::string> shots;
    const std::regex saved(R"(furlab-event: saved (furlab-\d{8}-\d{6}(?:-\d+)?\.png))");
    for (std::sregex_iterator it(log.begin(), log.end(), saved), end; it != end; ++it) shots.push_back((*it)[1]);
    ASSERT_EQ(shots.size(), 2u) << log;
    ASSERT_NE(shots[0], shots[1]);
    std::string err;
    const auto lagging = read_png((dir / shots[0]).string(), err), settled_img = read_png((dir / shots[1]).string(), err);
    ASSERT_TRUE(lagging && settled_img) << err;
    EXPECT_NE(lagging->rgba, settled_img->rgba) << "the lagging fur must look different from the settled one";
    fs::remove_all(dir);
}
