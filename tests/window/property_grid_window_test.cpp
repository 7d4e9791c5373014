// property_grid_window_test.cpp: the panel as a property editor (ui/property_grid.hpp)
// in the real editor under Xvfb, driven with xdotool: a setting that differs from its
// default has a reset button at its row's end and an unchanged one has none; "changed
// only" draws just the changed settings; the reset button sets its value back (the row
// leaves the list) as one undo step (Ctrl+Z brings it back). The script waits for the
// editor's --test-events lines, never for a fixed time.
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
    const std::string actions = R"(grep -q 'furlab-event: widget reset shells at' "$LOG" || { echo "no reset button for shells"; exit 1; }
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
