// coats_window_test.cpp: the coat tabs in the real editor under Xvfb, driven with
// xdotool: "+" and "Guard hairs" add a coat over the look's one (its tab chosen),
// solo shows it alone in the view (the F12 picture changes, and back), Ctrl+Z takes
// the coat away and Ctrl+Shift+Z brings it back, and the autosaved session holds
// both coats by name. The script waits for the editor's --test-events lines (the
// coat widgets' positions are said whenever they move), never for a fixed time.
#include "assets/image_io.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"
#include "tests/window/window_pictures.hpp"

#include <gtest/gtest.h>

using namespace furlab;
using test::pictures;
using test::shot;
using test::editor_session;
using test::fresh_dir;
using test::read_all;
namespace fs = std::filesystem;

namespace {
// Bash: the last position the editor said for coat widget NAME.
std::string at(const std::string& name) {
    return "$(grep 'furlab-event: coat widget " + name + " at' \"$LOG\" | tail -n 1 | sed 's/.* at //')";
}
// Bash: clicks coat widget NAME where the editor last said it is.
std::string click(const std::string& name) {
    return "xdotool mousemove " + at(name) + " click 1\n";
}
}  // namespace

TEST(EditorWindow, CoatTabsAddGuardHairsSoloThemAndUndoTheCoat) {
    const fs::path dir = fresh_dir("editor-coats");
    const std::string actions = test::fold_presets_script() + R"(N=$(grep -c 'furlab-event: coat widgets told' "$LOG")
)" + click("coat add") + R"(wait_count 'furlab-event: coat widgets told' $((N + 1)) || exit 1
grep -q 'furlab-event: coat widget coat add guard hairs at' "$LOG" || { echo "no menu"; exit 1; }
)" + click("coat add guard hairs") + R"(wait_for 'furlab-event: coats 2 active 1 solo -1' || exit 1
)" + shot(1) + click("coat solo") + R"(wait_for 'furlab-event: coats 2 active 1 solo 1' || exit 1
)" + shot(2) + click("coat solo") + R"(wait_count 'furlab-event: coats 2 active 1 solo -1' 2 || exit 1
xdotool mousemove 300 300
xdotool key ctrl+z
wait_for 'furlab-event: coats 1 active 0 solo -1' || exit 1
)" + shot(3) + R"(xdotool key ctrl+shift+z
wait_for 'furlab-event: coats 2 active 0 solo -1' || exit 1
wait_for 'furlab-event: autosaved' || exit 1
# The look is unsaved (Ctrl+Q would ask): the autosave is what this test reads.
kill $P
wait $P
exit 0
)";
    ASSERT_EQ(editor_session(dir, "coats", "--size 1280x800", actions), 0) << read_all(dir / "coats.out");
    const std::string log = read_all(dir / "coats.log");
    const std::vector<Image> shots = pictures(dir, log);
    ASSERT_EQ(shots.size(), 3u) << log;
    // Two coats, the guard hairs alone, one coat again: each differs from the others.
    EXPECT_NE(shots[0].rgba, shots[1].rgba) << "solo did not change the view";
    EXPECT_NE(shots[0].rgba, shots[2].rgba) << "the added coat did not show";
    EXPECT_NE(shots[1].rgba, shots[2].rgba);
    const std::string autosave = read_all(dir / "furlab" / "autosave.json");
    EXPECT_NE(autosave.find("\"name\": \"guard hairs\""), std::string::npos) << autosave;
    EXPECT_NE(autosave.find("\"name\": \"coat\""), std::string::npos) << autosave;
    fs::remove_all(dir);
}
