// export_window_test.cpp: View > Export turntable... in the real editor under Xvfb,
// driven with xdotool: Ctrl+E opens the dialog, the fields are typed into (frames,
// size, the file), Export writes an animated WebP that decodes with the frames and
// size asked for, the editor says so on stderr, and its own view is the same picture
// before and after (F12). A folder that does not exist is refused before anything is
// drawn; a long export stopped with Cancel leaves no .webp and no temporary; an
// export asked for while the look's mesh still imports is refused, naming it. The
// script waits for the editor's --test-events lines ("export widgets ...", "export
// done", "export cancelled"), never for a fixed time.
#include "assets/image_io.hpp"
#include "renderer/webp_animation.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"
#include "tests/skinned_gltf.hpp"
#include "tests/window/editor_session.hpp"

#include <gtest/gtest.h>

#include <regex>

using namespace furlab;
using test::fresh_dir;
using test::read_all;
namespace fs = std::filesystem;

namespace {

// Helpers for the script: `at NAME` is where the dialog's widget NAME was last said
// to be; `set_field NAME TEXT` clicks it (every field selects its text whole when
// clicked) and types TEXT over it. No Ctrl+A: under load its Ctrl and A can reach the
// editor in different frames, and the A is then typed.
const char* kDialogHelpers = R"sh(
at() { grep -o 'furlab-event: export widgets.*' "$LOG" | tail -n 1 | grep -o " $1 [0-9]* [0-9]*" | awk '{print $2, $3}'; }
set_field() {
  local X Y; read X Y < <(at "$1")
  xdotool mousemove $X $Y click 1
  wait_frames 2 || return 1
  xdotool type --delay 40 "$2"
  wait_frames 2
}
click() { local X Y; read X Y < <(at "$1"); xdotool mousemove $X $Y click 1; }
open_dialog() {
  xdotool mousemove 300 300 key ctrl+e
  wait_for 'furlab-event: export dialog open' || return 1
  wait_for 'furlab-event: export widgets' || return 1
  wait_frames 3
}
)sh";

int session(const fs::path& dir, const std::string& name, const std::string& args, const std::string& actions) {
    return test::editor_session(dir, name, args, kDialogHelpers + actions);
}

}  // namespace

TEST(EditorWindow, TheExportDialogWritesAnAnimatedWebPAndLeavesTheViewAsItWas) {
    const fs::path dir = fresh_dir("editor-export");
    // A still look, so that the view's two pictures can only differ if the export
    // changed the view.
    ASSERT_EQ(session(dir, "export", "--size 640x480 --set wind_strength=0 --set gravity=0", R"(
xdotool mousemove 300 300 key F12
wait_for 'furlab-event: saved furlab-' || exit 1
open_dialog || exit 1
set_field frames 3 || exit 1
set_field width 80 || exit 1
set_field height 60 || exit 1
set_field path "$DIR/turn.webp" || exit 1
click start
wait_for 'furlab-event: export done' || exit 1
wait_frames 2 || exit 1
xdotool mousemove 300 300 key F12
wait_count 'furlab-event: saved furlab-' 2 || exit 1
)"),
              0)
        << read_all(dir / "export.out");
    const std::string log = read_all(dir / "export.log");
    const fs::path out = dir / "turn.webp";
    EXPECT_NE(log.find("furlab: exported " + out.string() + " (3 frames, 80x60, "), std::string::npos) << log;
    int frames = 0, w = 0, h = 0, loops = -1;
    std::string err;
    ASSERT_TRUE(webp_animation_info(out.string(), frames, w, h, loops, err)) << err;
    EXPECT_EQ(frames, 3);
    EXPECT_EQ(w, 80);
    EXPECT_EQ(h, 60);
    EXPECT_EQ(loops, 0);
    const auto shots = test::screenshots(log);
    ASSERT_EQ(shots.size(), 2u) << log;
    const auto before = read_png((dir / shots[0]).string(), err), after = read_png((dir / shots[1]).string(), err);
    ASSERT_TRUE(before && after) << err;
    EXPECT_TRUE(before->rgba == after->rgba) << "the export changed the editor's view";
    fs::remove_all(dir);
}

// A skinned model's clip in the export: 60 frames of it into one WebP, and the command
// line the dialog gives plays the same clip.
TEST(EditorWindow, TheExportPlaysTheModelsClip) {
    const fs::path dir = fresh_dir("editor-export-clip");
    test::write_bytes(dir / "cylinder.gltf", test::bending_cylinder_gltf());
    ASSERT_EQ(session(dir, "clip", "--size 640x480 --set shells=8 --set animation=0 --model " + (dir / "cylinder.gltf").string(),
                      R"(
wait_for 'furlab-event: timeline shown 1 clips' || exit 1
open_dialog || exit 1
set_field frames 60 || exit 1
set_field width 48 || exit 1
set_field height 36 || exit 1
set_field path "$DIR/clip.webp" || exit 1
click start
wait_for 'furlab-event: export done' || exit 1
)"),
              0)
        << read_all(dir / "clip.out");
    const std::string log = read_all(dir / "clip.log");
    int frames = 0, w = 0, h = 0, loops = -1;
    std::string err;
    ASSERT_TRUE(webp_animation_info((dir / "clip.webp").string(), frames, w, h, loops, err)) << err;
    EXPECT_EQ(frames, 60);
    EXPECT_NE(log.find("animation=0"), std::string::npos) << "the export's command line plays the clip: " << log;
    fs::remove_all(dir);
}

TEST(EditorWindow, TheExportDialogRefusesAMissingFolderAndCancelLeavesNoFile) {
    const fs::path dir = fresh_dir("editor-export-cancel");
    ASSERT_EQ(session(dir, "cancel", "--size 640x480", R"(
open_dialog || exit 1
set_field frames 1000 || exit 1
set_field width 160 || exit 1
set_field height 120 || exit 1
set_field path "$DIR/nope/turn.webp" || exit 1
click start
wait_for 'furlab-event: export refused: file: the folder' || exit 1
wait_frames 3 || exit 1
set_field path "$DIR/turn.webp" || exit 1
click start
wait_for 'furlab-event: export progress 2/1000' || exit 1
wait_for ' cancel ' || exit 1
wait_frames 2 || exit 1
click cancel
wait_for 'furlab-event: export cancelled' || exit 1
xdotool key Escape
wait_for 'furlab-event: export dialog closed' || exit 1
)"),
              0)
        << read_all(dir / "cancel.out");
    const std::string log = read_all(dir / "cancel.log");
    EXPECT_EQ(log.find("export started " + (dir / "nope").string()), std::string::npos) << log;
    EXPECT_NE(log.find("export cancelled after "), std::string::npos) << log;
    EXPECT_NE(log.find("of 1000 frames; no .webp written"), std::string::npos) << log;
    EXPECT_EQ(log.find("export done"), std::string::npos) << log;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        EXPECT_EQ(name.find(".webp"), std::string::npos) << "left " << e.path();
        EXPECT_EQ(name.find(".tmp-"), std::string::npos) << "left " << e.path();
    }
    EXPECT_FALSE(fs::exists(dir / "nope"));
    fs::remove_all(dir);
}

// The mesh named at start (300,000 triangles) still importing when Export is clicked:
// the renderer draws the sphere for it meanwhile, so the export is refused, naming the
// file, and goes ahead once the mesh is in. Whatever the timing, no export starts
// before the mesh has loaded (it used to, and exported the sphere).
TEST(EditorWindow, AnExportWhileTheModelLoadsWaitsForIt) {
    const fs::path dir = fresh_dir("editor-export-loading");
    test::write_bytes(dir / "big.obj", test::blob_obj(400, 376));
    // Few shells and no fins: every frame draws the whole mesh once a layer.
    ASSERT_EQ(session(dir, "loading", "--size 640x480 --set shells=2 --set silhouette=none --model '" +
                                          (dir / "big.obj").string() + "'",
                      R"(
open_dialog || exit 1
click start
wait_for 'furlab-event: model-loaded big.obj' || exit 1
wait_frames 2 || exit 1
set_field frames 2 || exit 1
set_field width 80 || exit 1
set_field height 60 || exit 1
set_field path "$DIR/turn.webp" || exit 1
click start
wait_for 'furlab-event: export done' || exit 1
)"),
              0)
        << read_all(dir / "loading.out");
    const std::string log = read_all(dir / "loading.log");
    const size_t loaded = log.find("furlab-event: model-loaded big.obj");
    const size_t started = log.find("furlab-event: export started");
    ASSERT_NE(loaded, std::string::npos) << log;
    ASSERT_NE(started, std::string::npos) << log;
    EXPECT_GT(started, loaded) << "an export started while the mesh was loading: " << log;
    const size_t refused = log.find("furlab-event: export refused: big.obj is still loading: export once it is drawn");
    if (refused != std::string::npos) {
        EXPECT_LT(refused, loaded) << log;
    }
    std::cout << "[ measured ] the first Export was " << (refused != std::string::npos ? "refused" : "after the load")
              << "\n";
    fs::remove_all(dir);
}

// The artist's view is the clip: the camera orbited by a drag and the model turned by
// Shift+drag (the look's model_rotation) reach the export, and the command line the
// editor gives for it (`export command ...`, also the dialog's Copy) draws the same
// frames: the two WebP files are byte for byte the same (one encoder, one input).
// The dialog shows the first frame before Export is clicked.
TEST(EditorWindow, TheExportIsTheViewAndTheCommandLineMakesTheSameFrames) {
    const fs::path dir = fresh_dir("editor-export-same");
    const std::string cli = std::string("\"") + FURLAB_TEST_BINARY + "\"";
    // At 640x480 the panel starts at x 220: the drags are left of it, over the model.
    ASSERT_EQ(session(dir, "same", "--size 640x480 --set model=teapot", R"(
xdotool mousemove 100 300 mousedown 1
wait_frames 1 || exit 1
xdotool mousemove 150 330
wait_frames 2 || exit 1
xdotool mouseup 1
wait_frames 1 || exit 1
xdotool mousemove 100 250 keydown shift mousedown 1
wait_frames 1 || exit 1
xdotool mousemove 180 250
wait_frames 2 || exit 1
xdotool mouseup 1 keyup shift
wait_for 'furlab-event: model turned to' || exit 1
open_dialog || exit 1
set_field frames 3 || exit 1
set_field width 96 || exit 1
set_field height 72 || exit 1
set_field path "$DIR/view.webp" || exit 1
wait_for 'furlab-event: export first frame 240x180' || exit 1
click start
wait_for 'furlab-event: export done' || exit 1
CMD=$(grep -o 'furlab-event: export command furlab render .*' "$LOG" | tail -n 1 | sed -e 's/^furlab-event: export command furlab //' -e 's/ --out .*$//')
echo "$CMD" > "$DIR/command.txt"
eval ")" + cli + R"( $CMD --out '$DIR/cli.webp'" > "$DIR/cli.out" 2>&1 || { cat "$DIR/cli.out"; exit 1; }
)"),
              0)
        << read_all(dir / "same.out");
    const std::string log = read_all(dir / "same.log");
    const std::string command = read_all(dir / "command.txt");
    // The turn by hand is in the look, the orbit in the view.
    EXPECT_NE(command.find("--set model_rotation="), std::string::npos) << command;
    EXPECT_EQ(command.find("--view 20.0"), std::string::npos) << "the camera was orbited: " << command;
    const std::string editor = read_all(dir / "view.webp"), line = read_all(dir / "cli.webp");
    ASSERT_FALSE(editor.empty()) << log;
    ASSERT_FALSE(line.empty()) << read_all(dir / "cli.out");
    EXPECT_TRUE(editor == line) << "the editor's export and `furlab render " << command << "` differ";
    fs::remove_all(dir);
}
