// maps_window_test.cpp: a map field's browser in the real editor under Xvfb, driven
// with xdotool as an artist would: the search finds "colour map", its "..." opens the
// browser in the map's folder, the image under the pointer is previewed at its size,
// a click sets it (the coat turns its colour) as one undoable edit, and the browser's
// Export UV layout writes the model's layout at the map's size beside it. The script
// waits for the editor's --test-events lines, never for a fixed time.
#include "assets/image_io.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"
#include "tests/window/window_pictures.hpp"

#include <gtest/gtest.h>

using namespace furlab;
using test::pictures;
using test::shot;
namespace fs = std::filesystem;

namespace {

// Under the one key light (the studio's white highlights would dilute the map's red).
const std::string kArgs = "--size 1280x800 --set wind_strength=0 --set gravity=0 --set environment=none "
                          "--set shadows=false --set self_shadow=0";

void write_image(const fs::path& file, int w, int h, uint8_t r, uint8_t g, uint8_t b) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(static_cast<size_t>(w) * h * 4, 255);
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        img.rgba[i] = r;
        img.rgba[i + 1] = g;
        img.rgba[i + 2] = b;
    }
    std::string err;
    EXPECT_TRUE(write_png(file.string(), img, err)) << err;
}

// Bash: the colour map's "..." found through the search (the panel is taller than the
// window), clicked, and the browser's entries and its path field's focus waited for.
const std::string kOpenBrowser = R"sh(S=$(grep -m1 'furlab-event: search box at' "$LOG" | sed 's/.* at //')
xdotool mousemove $S click 1
wait_for 'furlab-event: search box focused' || exit 1
xdotool type --delay 30 'colour map'
xdotool key Return
wait_for 'furlab-event: search "colour map" widgets told' || exit 1
B=$(grep 'furlab-event: widget browse color_map at' "$LOG" | tail -n 1 | sed 's/.* at //')
xdotool mousemove $B click 1
wait_for 'furlab-event: map browser open in' || exit 1
wait_for 'furlab-event: map browser entry red.png at' || exit 1
# The browser's path field takes the keyboard a frame after it opens (the second
# "typing on", after the search box's); a click before that was lost to the focus
# moving, under load. Clicks wait for it.
wait_count 'furlab-event: typing on' 2 || exit 1
)sh";

double red_over_blue(const Image& img) {
    double r = 0, b = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        r += img.rgba[i];
        b += img.rgba[i + 2];
    }
    return r / std::max(b, 1.0);
}

}  // namespace

TEST(EditorWindow, AMapChosenInItsBrowserIsPreviewedAndColoursTheCoatAsOneUndoStep) {
    const fs::path dir = test::fresh_dir("editor-map-browser");
    write_image(dir / "red.png", 64, 32, 255, 40, 30);
    // The browser opens in the working directory (no map, no model file yet).
    const std::string actions = "wait_frames 2 || exit 1\n" + shot(1) + kOpenBrowser +
                                R"sh(E=$(grep -m1 'furlab-event: map browser entry red.png at' "$LOG" | sed 's/.* at //')
xdotool mousemove $E
wait_for "furlab-event: map preview $DIR/red.png 64x32" || exit 1
xdotool click 1
wait_for 'furlab-event: map browser closed' || exit 1
wait_frames 3 || exit 1
)sh" + shot(2) + "xdotool key ctrl+z\nwait_frames 3 || exit 1\n" + shot(3);
    ASSERT_EQ(test::editor_session(dir, "browse", kArgs, actions), 0) << test::read_all(dir / "browse.out");
    const std::string log = test::read_all(dir / "browse.log");
    EXPECT_NE(log.find("furlab-event: map browser open in " + dir.string()), std::string::npos) << log;
    const std::vector<Image> shots = pictures(dir, log);
    ASSERT_EQ(shots.size(), 3u) << log;
    EXPECT_GT(red_over_blue(shots[1]), 1.5 * red_over_blue(shots[0]))
        << red_over_blue(shots[0]) << " -> " << red_over_blue(shots[1]) << ": the red map did not colour the coat";
    EXPECT_EQ(shots[0].rgba, shots[2].rgba) << "Ctrl+Z did not take the map back";
    fs::remove_all(dir);
}

TEST(EditorWindow, TheMapBrowsersExportUvLayoutWritesItBesideTheMapAtItsSize) {
    const fs::path dir = test::fresh_dir("editor-uv-layout");
    write_image(dir / "red.png", 96, 48, 255, 40, 30);
    write_image(dir / "sphere-uv-layout.png", 8, 8, 0, 0, 0);  // there already: kept
    const std::string actions = kOpenBrowser + R"sh(X=$(grep -m1 'furlab-event: map browser entry Export UV layout at' "$LOG" | sed 's/.* at //')
xdotool mousemove $X click 1
wait_for 'furlab-event: uv layout written' || exit 1
xdotool key Escape
wait_for 'furlab-event: map browser closed' || exit 1
)sh";
    ASSERT_EQ(test::editor_session(dir, "layout", kArgs + " --set color_map=" + (dir / "red.png").string(), actions), 0)
        << test::read_all(dir / "layout.out");
    const std::string log = test::read_all(dir / "layout.log");
    EXPECT_NE(log.find("furlab-event: uv layout written " + (dir / "sphere-uv-layout-2.png").string()), std::string::npos)
        << log;
    std::string err;
    std::optional<Image> kept = read_png((dir / "sphere-uv-layout.png").string(), err);
    ASSERT_TRUE(kept) << err;
    EXPECT_EQ(kept->width, 8) << "a file already there was written over";
    std::optional<Image> layout = read_png((dir / "sphere-uv-layout-2.png").string(), err);
    ASSERT_TRUE(layout) << err;
    EXPECT_EQ(layout->width, 96);
    EXPECT_EQ(layout->height, 48);
    fs::remove_all(dir);
}
