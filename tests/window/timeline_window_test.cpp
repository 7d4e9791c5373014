// timeline_window_test.cpp: a skinned model's clip in the editor, as an artist plays
// it: the timeline appears for a model with clips (and not for the sphere), Space
// plays and pauses it, the clip's time has moved on while it played, and the preview
// then shows the fur bent with the model. The editor says "timeline ..." with
// --test-events; the script waits for those, never for a fixed time.
#include "assets/image_io.hpp"
#include "tests/skinned_gltf.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include <gtest/gtest.h>

#include <regex>

using namespace furlab;
namespace fs = std::filesystem;

TEST(EditorWindow, SpacePlaysAndPausesAModelsClip) {
    const fs::path dir = test::fresh_dir("editor-timeline");
    test::write_bytes(dir / "cylinder.gltf", test::bending_cylinder_gltf());
    const std::string args = "--size 1280x800 --model " + (dir / "cylinder.gltf").string() +
                             " --set wind_strength=0 --set animation=0 --set animation_speed=0.25";
    ASSERT_EQ(test::editor_session(dir, "timeline", args, R"(wait_for 'furlab-event: timeline shown 1 clips' || exit 1
wait_frames 2 || exit 1
xdotool key F12
wait_for 'furlab-event: saved furlab-' || exit 1
xdotool mousemove 300 300
xdotool key space
wait_for 'furlab-event: timeline playing at' || exit 1
wait_editor_seconds 0.6 || exit 1
xdotool key space
wait_for 'furlab-event: timeline paused at' || exit 1
wait_frames 2 || exit 1
xdotool key F12
wait_count 'furlab-event: saved furlab-' 2 || exit 1
)"),
              0)
        << test::read_all(dir / "timeline.out");
    const std::string log = test::read_all(dir / "timeline.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(timeline paused at ([0-9.]+))"))) << log;
    const double paused = std::stod(m[1]);
    // At a quarter speed the clip played 0.6 s of the editor's clock at least, and at
    // most the clock between the last frame before Space and the first after the
    // second Space: a loaded machine's long frames move the clip on, and at full
    // speed two of them had wrapped the 2 s clip round to its start.
    const size_t played = log.find("timeline playing at"), stopped = log.find("timeline paused at");
    const std::regex frame(R"(frame [0-9]+ drawn at ([0-9.]+))");
    double before = 0.0, after = -1.0;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), frame); it != std::sregex_iterator(); ++it) {
        const size_t at = static_cast<size_t>(it->position(0));
        if (at < played) before = std::stod((*it)[1]);
        if (at > stopped && after < 0) after = std::stod((*it)[1]);
    }
    ASSERT_GT(after, before) << log;
    EXPECT_GT(paused, 0.25 * 0.6 - 1e-3) << "the clip played for 0.6 s of the editor's clock";
    EXPECT_LT(paused, 0.25 * (after - before) + 1e-3) << log;
    const std::vector<std::string> shots = test::screenshots(log);
    ASSERT_EQ(shots.size(), 2u) << log;
    std::string err;
    const auto start = read_png((dir / shots[0]).string(), err), bent = read_png((dir / shots[1]).string(), err);
    ASSERT_TRUE(start && bent) << err;
    EXPECT_NE(start->rgba, bent->rgba) << "the paused clip shows the model bent";
    fs::remove_all(dir);
}

TEST(EditorWindow, NoTimelineForAModelWithoutClips) {
    const fs::path dir = test::fresh_dir("editor-no-timeline");
    ASSERT_EQ(test::editor_session(dir, "still", "--size 1280x800 --model teapot", R"(wait_for 'furlab-event: ready' || exit 1
wait_frames 3 || exit 1
)"),
              0)
        << test::read_all(dir / "still.out");
    EXPECT_EQ(test::read_all(dir / "still.log").find("timeline shown"), std::string::npos);
    fs::remove_all(dir);
}
