// property_grid_window_test.cpp: the panel as a property editor (ui/property_grid.hpp)
// in the real editor under Xvfb, driven with xdotool: a setting that differs from its
// default has a reset button at its row's end and an unchanged one has none; "changed
// only" draws just the changed settings; the reset button sets its value back (the row
// leaves the list) as one undo step (Ctrl+Z brings it back); a row's right-click
// "Copy as --set" gives the command line the editor's value exactly (`furlab render`
// with it draws the same frame as with the autosaved look); in "compare", the coats
// side by side, an edit of one coat's cell changes that coat only. The scripts wait for the
// editor's --test-events lines, never for a fixed time.
#include "assets/image_io.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace furlab;
using test::editor_session;
using test::fresh_dir;
using test::read_all;
namespace fs = std::filesystem;

namespace {
// The keys a "changed only on draws k1 k2 ..." line lists.
std::vector<std::string> keys_of(const std::string& line) {
    std::vector<std::string> keys;
    const size_t at = line.find(" draws");
    if (at == std::string::npos) return keys;
    std::istringstream in(line.substr(at + 6));
    for (std::string k; in >> k;) keys.push_back(k);
    return keys;
}
bool has(const std::vector<std::string>& keys, const std::string& key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}
}  // namespace

TEST(PropertyGrid, TheResetButtonAndChangedOnlyShowWhatDiffers) {
    const fs::path dir = fresh_dir("property-grid");
    // The presets folded first: the library's list would push the shells group below
    // the window's edge.
    const std::string actions = test::fold_presets_script() +
                                R"(grep -q 'furlab-event: widget reset shells at' "$LOG" || { echo "no reset button for shells"; exit 1; }
grep -q 'furlab-event: widget reset length at' "$LOG" && { echo "a reset button for an unchanged setting"; exit 1; }
xdotool mousemove $(grep -m1 'furlab-event: changed only at' "$LOG" | sed 's/.* at //') click 1
wait_for 'furlab-event: changed only widgets told' || exit 1
grep 'furlab-event: changed only on draws' "$LOG" | tail -n 1 > "$DIR/first.txt"
N=$(grep -c 'furlab-event: changed only widgets told' "$LOG")
xdotool mousemove $(grep 'furlab-event: widget reset shells at' "$LOG" | tail -n 1 | sed 's/.* at //') click 1
wait_count 'furlab-event: changed only widgets told' $((N + 1)) || exit 1
grep 'furlab-event: changed only on draws' "$LOG" | tail -n 1 > "$DIR/second.txt"
xdotool mousemove 300 300
xdotool key ctrl+z
wait_count 'furlab-event: changed only widgets told' $((N + 2)) || exit 1
grep 'furlab-event: changed only on draws' "$LOG" | tail -n 1 > "$DIR/third.txt"
kill $P
wait $P
exit 0
)";
    ASSERT_EQ(editor_session(dir, "grid", "--size 1280x800 --set shells=40 --set blur=none", actions), 0)
        << read_all(dir / "grid.out");
    const std::vector<std::string> first = keys_of(read_all(dir / "first.txt")),
                                   second = keys_of(read_all(dir / "second.txt")),
                                   third = keys_of(read_all(dir / "third.txt"));
    EXPECT_TRUE(has(first, "shells") && has(first, "blur")) << read_all(dir / "first.txt");
    EXPECT_FALSE(has(first, "length")) << "an unchanged setting is drawn: " << read_all(dir / "first.txt");
    EXPECT_FALSE(has(second, "shells")) << "the reset left shells changed: " << read_all(dir / "second.txt");
    EXPECT_TRUE(has(second, "blur")) << read_all(dir / "second.txt");
    EXPECT_TRUE(has(third, "shells")) << "Ctrl+Z did not undo the reset: " << read_all(dir / "third.txt");
    fs::remove_all(dir);
}

TEST(PropertyGrid, CopyAsSetGivesTheCommandLineTheEditorsValue) {
    const fs::path dir = fresh_dir("property-grid-copy");
    const std::string actions = R"(xdotool mousemove 300 300
xdotool key ctrl+f
wait_for 'furlab-event: search box focused' || exit 1
xdotool type --delay 60 'fur length'
wait_for 'furlab-event: search "fur length" widgets told' || exit 1
W=$(grep 'furlab-event: widget length at' "$LOG" | tail -n 1 | sed 's/.* at //')
[ -n "$W" ] || { echo "no length widget"; exit 1; }
# A drag on the value scrubs it: 17 pixels, a value of no round number.
xdotool mousemove $W mousedown 1
wait_frames 1 || exit 1
xdotool mousemove_relative -- 17 0
wait_frames 2 || exit 1
xdotool mouseup 1
wait_for 'furlab-event: autosaved' || exit 1
xdotool mousemove $W click 3
wait_for 'furlab-event: menu told' || exit 1
xdotool mousemove $(grep 'furlab-event: menu copy as --set at' "$LOG" | tail -n 1 | sed 's/.* at //') click 1
wait_for 'furlab-event: copied --set' || exit 1
kill $P
wait $P
exit 0
)";
    ASSERT_EQ(editor_session(dir, "copy", "--size 1280x800", actions), 0) << read_all(dir / "copy.out");
    const std::string log = read_all(dir / "copy.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("furlab-event: copied --set (length=[0-9.e-]+)\n"))) << log;
    const std::string assignment = m[1];
    EXPECT_NE(assignment, "length=0.12") << "the drag did not change the length";
    std::cout << "[ figures  ] copied --set " << assignment << "\n";
    const std::string bin = FURLAB_TEST_BINARY;
    ASSERT_EQ(test::run("\"" + bin + "\" render --size 160x120 --set " + assignment + " --out \"" +
                        (dir / "copied.png").string() + "\" > /dev/null 2>&1"),
              0);
    // The autosave is a session: its look, as a preset of its own.
    const nlohmann::json session = nlohmann::json::parse(read_all(dir / "furlab" / "autosave.json"), nullptr, false);
    ASSERT_TRUE(session.is_object() && session.contains("look")) << read_all(dir / "furlab" / "autosave.json");
    std::ofstream(dir / "editor.json") << session["look"].dump(2);
    ASSERT_EQ(test::run("\"" + bin + "\" render --size 160x120 --preset \"" + (dir / "editor.json").string() +
                        "\" --out \"" + (dir / "editor.png").string() + "\" > /dev/null 2>&1"),
              0);
    std::string e;
    const auto copied = read_png((dir / "copied.png").string(), e), editor = read_png((dir / "editor.png").string(), e);
    ASSERT_TRUE(copied && editor) << e;
    EXPECT_EQ(copied->rgba, editor->rgba) << assignment << ": the command line draws another length";
    fs::remove_all(dir);
}

TEST(PropertyGrid, AnEditInTheCompareViewChangesThatCoatOnly) {
    const fs::path dir = fresh_dir("property-grid-compare");
    const std::string husky = std::string(FURLAB_TEST_SOURCE_DIR) + "/presets/library/husky.json";
    const std::string actions = test::fold_presets_script() + R"(xdotool mousemove $(grep 'furlab-event: coat widget coat compare at' "$LOG" | tail -n 1 | sed 's/.* at //') click 1
wait_for 'furlab-event: coat widget compare coats.1.length at' || exit 1
wait_for 'furlab-event: coat widgets told' || exit 1
C=$(grep 'furlab-event: coat widget compare coats.1.length at' "$LOG" | tail -n 1 | sed 's/.* at //')
# A drag on the guard hairs' length: it moves, the undercoat's stays.
xdotool mousemove $C mousedown 1
wait_frames 1 || exit 1
xdotool mousemove_relative -- 25 0
wait_frames 2 || exit 1
xdotool mouseup 1
wait_for 'furlab-event: autosaved' || exit 1
kill $P
wait $P
exit 0
)";
    ASSERT_EQ(editor_session(dir, "compare", "--size 1280x800 --preset " + husky, actions), 0)
        << read_all(dir / "compare.out");
    const nlohmann::json session = nlohmann::json::parse(read_all(dir / "furlab" / "autosave.json"), nullptr, false);
    ASSERT_TRUE(session.is_object() && session.contains("look")) << read_all(dir / "furlab" / "autosave.json");
    const nlohmann::json& coats = session["look"]["coats"];
    ASSERT_EQ(coats.size(), 2u) << session.dump(2);
    EXPECT_DOUBLE_EQ(coats[0].value("length", 0.0), 0.07) << "the undercoat changed: " << coats.dump(2);
    EXPECT_NE(coats[1].value("length", 0.0), 0.15) << "the guard hairs did not change: " << coats.dump(2);
    std::cout << "[ figures  ] guard hairs' length after the edit: " << coats[1].value("length", 0.0) << "\n";
    fs::remove_all(dir);
}

// Numbers as in Blender: a Ctrl+drag snaps (thickness to a hundredth); a double-click
// types a value exactly and Tab moves on to type the next (length, then density); a
// value typed and entered keeps the focus, and Up and Down step it by one (shells).
// Each value is typed once the editor says its field has the keys ("typing KEY").
TEST(PropertyGrid, ScrubbingTypingTabAndStepsSetValuesAsTheArtistMeantThem) {
    const fs::path dir = fresh_dir("property-grid-numbers");
    // The presets folded first, so that every changed row is in the window.
    const std::string actions = test::fold_presets_script() + R"sh(xdotool mousemove $(grep -m1 'furlab-event: changed only at' "$LOG" | sed 's/.* at //') click 1
wait_for 'furlab-event: changed only widgets told' || exit 1
at() { grep "furlab-event: widget $1 at" "$LOG" | tail -n 1 | sed 's/.* at //'; }
[ -n "$(at thickness)" ] && [ -n "$(at length)" ] && [ -n "$(at shells)" ] || { echo "a widget is not told"; exit 1; }
xdotool mousemove $(at thickness) mousedown 1
wait_frames 1 || exit 1
xdotool keydown ctrl mousemove_relative -- 23 0
wait_frames 2 || exit 1
xdotool mouseup 1 keyup ctrl
wait_frames 1 || exit 1
# Each value typed once its field has the keyboard (the editor says which).
xdotool mousemove $(at length) click --repeat 2 --delay 80 1
wait_for 'furlab-event: typing length' || exit 1
# The first click types; the second (one frame a button change) selects it all.
wait_frames 4 || exit 1
xdotool type --delay 60 '0.2345'
xdotool key Tab
wait_for 'furlab-event: typing density' || exit 1
xdotool type --delay 60 '0.55'
xdotool key Return
wait_frames 1 || exit 1
xdotool mousemove $(at shells) click --repeat 2 --delay 80 1
wait_for 'furlab-event: typing shells' || exit 1
wait_frames 4 || exit 1
T=$(grep -c 'furlab-event: typing off' "$LOG")
xdotool type --delay 60 '47'
xdotool key Return
# Up and Down step the focused value once the typing has ended (not in its frame).
wait_count 'furlab-event: typing off' $((T + 1)) || exit 1
xdotool key Up
wait_frames 2 || exit 1
xdotool key Up
wait_frames 2 || exit 1
xdotool key Down
# The autosave that holds the last step (earlier ones hold the steps before it).
for i in $(seq 1 600); do
  grep -q '"shells": 48' "$DIR/furlab/autosave.json" 2> /dev/null && break
  kill -0 $P 2> /dev/null || { echo "the editor ended"; exit 1; }
  [ $i = 600 ] && { echo "shells 48 was never autosaved"; cat "$DIR/furlab/autosave.json"; exit 1; }
  sleep 0.2
done
kill $P
wait $P
exit 0
)sh";
    ASSERT_EQ(editor_session(dir, "numbers",
                             "--size 1280x800 --set length=0.2 --set density=0.8 --set thickness=0.25 --set shells=40",
                             actions),
              0)
        << read_all(dir / "numbers.out");
    const nlohmann::json session = nlohmann::json::parse(read_all(dir / "furlab" / "autosave.json"), nullptr, false);
    ASSERT_TRUE(session.is_object() && session.contains("look")) << read_all(dir / "furlab" / "autosave.json");
    const nlohmann::json& look = session["look"];
    const nlohmann::json& coat = look["coats"][0];
    const double thickness = coat.value("thickness", 0.0);
    std::cout << "[ figures  ] thickness after a 23 px Ctrl+drag from 0.25: " << thickness << "\n";
    EXPECT_GT(thickness, 0.25) << look.dump(2);
    EXPECT_NEAR(thickness * 100.0, std::round(thickness * 100.0), 1e-4) << "not snapped to a hundredth";
    EXPECT_FLOAT_EQ(static_cast<float>(coat.value("length", 0.0)), 0.2345f) << look.dump(2);
    EXPECT_FLOAT_EQ(static_cast<float>(coat.value("density", 0.0)), 0.55f) << "Tab did not type the next value";
    EXPECT_EQ(look["view"].value("shells", 0), 48) << look.dump(2);
    fs::remove_all(dir);
}
