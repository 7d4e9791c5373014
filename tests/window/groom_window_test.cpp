// groom_window_test.cpp: the Groom mode in the real editor under Xvfb, driven with
// xdotool as an artist paints: G turns it on, a drag across the model combs the fur
// there (the picture changes, and its brush circle is told); Ctrl+Z gives back the
// picture and the maps byte for byte (their hash as before the stroke), Ctrl+Shift+Z
// the painted ones; a drag that starts off the model orbits and paints nothing; the
// strokes are unsaved changes, so Ctrl+Q asks, and "Save and quit" writes the comb
// map beside the preset, which names it; a killed editor's strokes come back with the
// restored look. The scripts wait for the editor's --test-events lines, never for a
// fixed time.
#include "assets/image_io.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"
#include "tests/window/window_pictures.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>

using namespace furlab;
using test::pictures;
using test::shot;
namespace fs = std::filesystem;

namespace {
// A still look, small maps (the surface is made at once), at the size of the other
// window tests.
const std::string kArgs = "--size 1024x640 --set wind_strength=0 --set gravity=0 --set groom_map_size=256";

std::string hash_after(const std::string& log, const std::string& event) {
    std::smatch m;
    const std::regex re(event + R"([^\n]*maps ([0-9a-f]{16}))");
    std::string last;
    for (std::sregex_iterator it(log.begin(), log.end(), re), end; it != end; ++it) last = (*it)[1];
    return last;
}
}  // namespace

TEST(GroomWindow, ADragCombsTheFurUndoGivesTheMapsBackAndSavingWritesThemBesideThePreset) {
    const fs::path dir = test::fresh_dir("groom-window");
    ASSERT_EQ(test::editor_session(dir, "groom", kArgs, "wait_frames 2 || exit 1\n" + shot(1) + R"(
xdotool mousemove 100 100 key g
wait_for 'furlab-event: groom surface ready' || exit 1
read CX CY R < <(grep -o 'groom model at [0-9]* [0-9]* radius [0-9]*' "$LOG" | tail -n 1 | awk '{print $4, $5, $7}')
xdotool mousemove $((CX - R / 2)) $CY
wait_for 'furlab-event: brush circle radius' || exit 1
xdotool mousedown 1
wait_frames 1 || exit 1
for i in 1 2 3 4 5 6; do xdotool mousemove_relative -- $((R / 6)) 0; wait_frames 1 || exit 1; done
xdotool mouseup 1
wait_for 'furlab-event: groom stroke comb' || exit 1
wait_frames 3 || exit 1
)" + shot(2) + R"(xdotool key ctrl+z
wait_for 'furlab-event: groom undone' || exit 1
wait_frames 3 || exit 1
)" + shot(3) + R"(xdotool key ctrl+shift+z
wait_for 'furlab-event: groom redone' || exit 1
# A drag that starts off the model orbits: no stroke.
xdotool mousemove 20 $CY mousedown 1
wait_frames 1 || exit 1
for i in 1 2 3; do xdotool mousemove_relative -- 20 0; wait_frames 1 || exit 1; done
xdotool mouseup 1
wait_frames 2 || exit 1
)" + shot(4) + R"(xdotool key ctrl+q
wait_for 'furlab-event: quit dialog save_and_quit at' || exit 1
wait_frames 2 || exit 1
xdotool type --delay 60 'groomed'
wait_frames 2 || exit 1
read QX QY < <(grep -o 'quit dialog save_and_quit at [0-9]* [0-9]*' "$LOG" | tail -n 1 | awk '{print $(NF-1), $NF}')
xdotool mousemove $QX $QY click 1
wait_for 'furlab-event: preset saved' || exit 1
)"),
              0)
        << test::read_all(dir / "groom.out");
    const std::string log = test::read_all(dir / "groom.log");
    const std::vector<Image> shots = pictures(dir, log);
    ASSERT_EQ(shots.size(), 4u) << log;
    EXPECT_NE(shots[0].rgba, shots[1].rgba) << "the stroke did not change the picture";
    EXPECT_EQ(shots[0].rgba, shots[2].rgba) << "Ctrl+Z did not give back the picture";
    EXPECT_NE(shots[3].rgba, shots[1].rgba) << "a drag off the model did not orbit";
    size_t strokes = 0;
    for (size_t at = log.find("groom stroke"); at != std::string::npos; at = log.find("groom stroke", at + 1)) ++strokes;
    EXPECT_EQ(strokes, 1u) << "a drag off the model painted";
    const std::string before = hash_after(log, "groom surface ready"), painted = hash_after(log, "groom stroke comb");
    EXPECT_FALSE(before.empty()) << log;
    EXPECT_NE(painted, before);
    EXPECT_EQ(hash_after(log, "groom undone"), before) << "the undo did not give back the maps byte for byte";
    EXPECT_EQ(hash_after(log, "groom redone"), painted);
    // Saved with the look: the comb map beside the preset, named by it, combed.
    const fs::path presets = dir / "data" / "furlab" / "presets";
    const std::string text = test::read_all(presets / "groomed.json");
    EXPECT_NE(text.find("\"comb_map\": \"groomed.comb.png\""), std::string::npos) << "named relative to the preset: " << text;
    std::string err;
    std::optional<Image> comb = read_image((presets / "groomed.comb.png").string(), err);
    ASSERT_TRUE(comb) << err;
    EXPECT_EQ(comb->width, 256);
    int combed = 0;
    for (size_t i = 0; i < comb->rgba.size(); i += 4) combed += comb->rgba[i] != 128 || comb->rgba[i + 1] != 128;
    EXPECT_GT(combed, 500) << "the saved map holds no stroke";
    // Byte for byte the maps painted (the editor's hash: for each of the comb, length,
    // density and colour maps whether it is there, then its bytes; only the comb is).
    uint64_t h = 1469598103934665603ull;
    for (int m = 0; m < 4; ++m) {
        h = (h ^ static_cast<uint64_t>(m == 0)) * 1099511628211ull;
        if (m == 0)
            for (uint8_t b : comb->rgba) h = (h ^ b) * 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    EXPECT_EQ(hex, painted) << "the saved map is not the painted one";
    fs::remove_all(dir);
}

// Unsaved strokes are autosaved with their maps: the editor killed (-9) after a
// stroke, the next start offers the look back, and restored it draws the same
// picture as before the kill, from the map written beside the autosave.
TEST(GroomWindow, AKilledEditorsStrokesComeBackWithTheRestoredLook) {
    const fs::path dir = test::fresh_dir("groom-killed");
    const fs::path first = dir / "first.log", second = dir / "second.log";
    std::ofstream(dir / "kill.sh") << "cd \"" << dir.string() << "\"\nexport XDG_DATA_HOME=\"" << (dir / "data").string()
                                   << "\"\n"
                                   << test::script_helpers(first) << "\"" << FURLAB_TEST_BINARY << "\" --test-events "
                                   << kArgs << R"( 2> "$LOG" &
P=$!
wait_for 'furlab-event: ready' || { kill $P; exit 1; }
xdotool mousemove 100 100 key g
wait_for 'furlab-event: groom surface ready' || { kill $P; exit 1; }
read CX CY R < <(grep -o 'groom model at [0-9]* [0-9]* radius [0-9]*' "$LOG" | tail -n 1 | awk '{print $4, $5, $7}')
xdotool mousemove $((CX - R / 2)) $((CY - R / 3)) mousedown 1
wait_frames 1 || { kill $P; exit 1; }
for i in 1 2 3 4; do xdotool mousemove_relative -- $((R / 4)) $((R / 6)); wait_frames 1 || { kill $P; exit 1; }; done
xdotool mouseup 1
wait_for 'furlab-event: groom stroke' || { kill $P; exit 1; }
wait_frames 3 || { kill $P; exit 1; }
)" << shot(1) << R"(wait_for 'furlab-event: autosaved' || { kill $P; exit 1; }
kill -9 $P
wait $P
LOG=")" << second.string() << R"("
")" << FURLAB_TEST_BINARY << "\" --test-events " << kArgs << R"( 2> "$LOG" &
P=$!
wait_for 'furlab-event: restore dialog restore at' || { kill $P; exit 1; }
wait_for 'furlab-event: ready' || { kill $P; exit 1; }
wait_frames 2 || { kill $P; exit 1; }
read BX BY < <(grep -o 'restore dialog restore at [0-9]* [0-9]*' "$LOG" | tail -n 1 | awk '{print $(NF-1), $NF}')
xdotool mousemove $BX $BY click 1
wait_for 'furlab-event: look restored' || { kill $P; exit 1; }
wait_frames 3 || { kill $P; exit 1; }
)" << shot(1) << R"(kill $P
wait $P
exit 0
)";
    ASSERT_EQ(test::run_under_xvfb(dir, "bash " + (dir / "kill.sh").string(), dir / "kill.out"), 0)
        << test::read_all(dir / "kill.out") << test::read_all(first) << test::read_all(second);
    const std::string autosave = test::read_all(dir / "furlab" / "autosave.json");
    EXPECT_NE(autosave.find("autosave.comb.png"), std::string::npos) << autosave;
    const std::vector<Image> before = pictures(dir, test::read_all(first)), after = pictures(dir, test::read_all(second));
    ASSERT_EQ(before.size(), 1u);
    ASSERT_EQ(after.size(), 1u);
    EXPECT_EQ(before[0].rgba, after[0].rgba) << "the restored look does not draw as the painted one did";
    fs::remove_all(dir);
}
