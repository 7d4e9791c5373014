// model_window_test.cpp: the artist's own models in the editor, in a real window under
// Xvfb driven with xdotool: the "Open model..." button opens the browser, a typed
// path of a generated OBJ loads it (the preview then differs from the sphere's, and
// Ctrl+Z brings the sphere back: one undoable edit); a file that does not load says
// so and the model stays (the preview as before); Escape closes the browser; a big
// mesh loads off the frame loop (frames keep coming) and Cancel drops it; a mesh file
// dropped on the window (by furlab_xdnd_drop, an X11 drag source: xdotool cannot drag
// files) loads; a colour map saved again shows with no input; a mesh named at start
// (--model) loads on the same worker while the sphere draws, and so does one a preset
// names. Every step waits for the editor's --test-events lines (editor_session.hpp),
// never for a time.
#include "assets/image_io.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"
#include "tests/window/window_pictures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

using namespace furlab;
using test::pictures;
using test::shot;
namespace fs = std::filesystem;

namespace {

// A still look (no wind), so that two pictures of the same model are the same.
const std::string kArgs = "--size 800x600 --set wind_strength=0 --set gravity=0";

// Bash: clicks the "Open model..." button and waits for the browser.
const std::string kOpenBrowser = R"(wait_for 'furlab-event: model open button at' || exit 1
read BX BY < <(grep -o 'model open button at [0-9]* [0-9]*' "$LOG" | tail -n 1 | awk '{print $(NF-1), $NF}')
N=$(grep -cF 'furlab-event: model browser open' "$LOG")
xdotool mousemove $BX $BY click 1
wait_count 'furlab-event: model browser open' $((N + 1)) || exit 1
wait_frames 1 || exit 1
)";

// Bash: types FILE into the browser's path box (it has the keyboard, its text
// selected whole) and Enter. No Ctrl+A: under load its Ctrl and A can reach the
// editor in different frames, and the A is then typed.
std::string type_path(const fs::path& file) {
    return "xdotool type --delay 30 '" + file.string() + "'\nxdotool key Return\n";
}

// The editor's line for big.obj's load: its time, the frames drawn meanwhile and the
// triangle count.
const std::regex kBigLoaded(R"(model-loaded big.obj in ([0-9.]+) s, (\d+) frames drawn meanwhile \((\d+) triangles)");

// Bash: drops FILE on the window named furlab (furlab_xdnd_drop), as a file manager does.
std::string drop_file(const fs::path& file) {
    return std::string("\"") + FURLAB_TEST_XDND_DROP + "\" furlab '" + file.string() + "' || exit 1\n";
}

int session(const fs::path& dir, const std::string& actions, const std::string& args = "") {
    return test::editor_session(dir, "model", kArgs + args, actions);
}

}  // namespace

TEST(EditorWindow, OpenModelLoadsATypedObjAndABadFileLeavesTheModel) {
    const fs::path dir = test::fresh_dir("editor-model");
    test::write_bytes(dir / "torus.obj", test::torus_obj(64, 32, true));
    test::write_bytes(dir / "bad.obj", "this is no mesh\n");
    ASSERT_EQ(session(dir, "wait_frames 2 || exit 1\n" + shot(1) + kOpenBrowser + type_path(dir / "bad.obj") +
                               R"(wait_for 'furlab-event: model-failed' || exit 1
wait_frames 2 || exit 1
)" + shot(2) + kOpenBrowser +
                               type_path(dir / "torus.obj") + R"(wait_for 'furlab-event: model-loaded torus.obj' || exit 1
wait_for 'furlab-event: model first frame' || exit 1
)" + shot(3) + kOpenBrowser +
                               R"(xdotool key Escape
wait_for 'furlab-event: model browser closed' || exit 1
xdotool key ctrl+z
wait_frames 3 || exit 1
)"),
              0)
        << test::read_all(dir / "model.out");
    const std::string log = test::read_all(dir / "model.log");
    const std::vector<Image> shots = pictures(dir, log);
    ASSERT_EQ(shots.size(), 3u) << log;
    EXPECT_EQ(shots[0].rgba, shots[1].rgba) << "a file that does not load must leave the model as it was";
    EXPECT_NE(shots[0].rgba, shots[2].rgba) << "the torus must look different from the sphere";
    // The failure is the one line the importer gives, naming the file.
    EXPECT_NE(log.find("furlab-event: model-failed " + (dir / "bad.obj").string() + ": "), std::string::npos) << log;
    // Twice open (Escape closed the last), the recent models kept for the next start.
    EXPECT_NE(test::read_all(dir / "furlab" / "recent_models.json").find((dir / "torus.obj").string()), std::string::npos);
    fs::remove_all(dir);
}

// A big mesh: the import runs on a worker, so frames keep being
// drawn while it loads; after Ctrl+Z (the sphere again) a second load of it is
// cancelled with the bar's Cancel, and the sphere stays.
TEST(EditorWindow, ABigMeshLoadsOffTheFrameLoopAndCancelDropsIt) {
    const fs::path dir = test::fresh_dir("editor-big-model");
    // 2 * 400 * 250 = 200,000 triangles: seconds to import, so that Cancel comes in time
    // (the million-triangle timing is measured by hand: furlab_make_mesh blob 1000 501).
    test::write_bytes(dir / "big.obj", test::blob_obj(400, 251));
    ASSERT_EQ(session(dir, "wait_frames 2 || exit 1\n" + kOpenBrowser + type_path(dir / "big.obj") +
                               R"(wait_for 'furlab-event: model-loaded big.obj' || exit 1
wait_for 'furlab-event: model first frame' || exit 1
xdotool key ctrl+z
wait_frames 2 || exit 1
)" + kOpenBrowser +
                               type_path(dir / "big.obj") + R"(wait_for 'for load 2' || exit 1
read CX CY < <(grep -o 'model cancel button at [0-9]* [0-9]* for load 2' "$LOG" | tail -n 1 | awk '{print $5, $6}')
xdotool mousemove $CX $CY click 1
wait_for 'furlab-event: model-cancelled big.obj' || exit 1
wait_frames 2 || exit 1
)"),
              0)
        << test::read_all(dir / "model.out");
    const std::string log = test::read_all(dir / "model.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, kBigLoaded))
        << log;
    EXPECT_EQ(m[3].str(), "200000");
    EXPECT_GE(std::stoi(m[2].str()), 2) << "the frame loop must go on while the mesh loads";
    std::cout << "[ measured ] " << m[0].str() << "\n";
    EXPECT_EQ(log.find("model-loaded big.obj", log.find("model-cancelled")), std::string::npos)
        << "the cancelled load must not become the model";
    fs::remove_all(dir);
}

// The model named at start (--model) loads on the same worker: the window draws (the
// sphere) from the first frame while it imports, and the mesh is the model in the end,
// framed and drawn, with no edit to undo.
TEST(EditorWindow, AStartUpModelLoadsOffTheFrameLoop) {
    const fs::path dir = test::fresh_dir("editor-start-model");
    // 400,000 triangles: twice the other tests' mesh, so that the import outlasts the
    // first frames' shader builds even on a loaded machine (at 200,000 it once took
    // 0.82 s, under two busy cores, while the first two frames took longer).
    test::write_bytes(dir / "big.obj", test::blob_obj(800, 251));
    ASSERT_EQ(session(dir, R"(wait_for 'furlab-event: model-loaded big.obj' || exit 1
wait_for 'furlab-event: model first frame' || exit 1
wait_frames 2 || exit 1
)", " --model '" + (dir / "big.obj").string() + "'"),
              0)
        << test::read_all(dir / "model.out");
    const std::string log = test::read_all(dir / "model.log");
    const size_t loading = log.find("furlab-event: model-loading big.obj");
    const size_t first_frame = log.find("furlab-event: frame 1 drawn");
    const size_t second_frame = log.find("furlab-event: frame 2 drawn");
    const size_t loaded = log.find("furlab-event: model-loaded big.obj");
    ASSERT_NE(loading, std::string::npos) << log;
    ASSERT_NE(loaded, std::string::npos) << log;
    EXPECT_LT(loading, first_frame) << "the import starts before the first frame, on the worker";
    EXPECT_LT(second_frame, loaded) << "frames must be drawn while the start-up model imports";
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, kBigLoaded))
        << log;
    EXPECT_EQ(m[3].str(), "400000");
    EXPECT_GE(std::stoi(m[2].str()), 2) << log;
    EXPECT_EQ(log.find("drawing the sphere"), std::string::npos) << "the sphere meanwhile is no failure: " << log;
    EXPECT_NE(log.find("furlab-event: model first frame", loaded), std::string::npos) << log;
    std::cout << "[ measured ] " << m[0].str() << "\n";
    fs::remove_all(dir);
}

// A preset naming a mesh the editor has not loaded (here dropped on the window; a
// preset switch or an undo alike): the mesh imports on the worker while frames keep
// coming, as at start-up. It used to import inside the next frame, the editor frozen.
TEST(EditorWindow, APresetNamingANewModelLoadsItOffTheFrameLoop) {
    const fs::path dir = test::fresh_dir("editor-preset-model");
    test::write_bytes(dir / "big.obj", test::blob_obj(400, 251));  // 200,000 triangles
    test::write_bytes(dir / "big look.json",
                      R"({"format": "furlab-preset", "version": 1, "name": "big", "params": {"model": "big.obj"}})");
    const std::string drop = drop_file(dir / "big look.json");
    ASSERT_EQ(session(dir, "wait_frames 2 || exit 1\n" + drop + R"(wait_for 'furlab-event: model-loaded big.obj' || exit 1
wait_for 'furlab-event: model first frame' || exit 1
wait_frames 2 || exit 1
)"),
              0)
        << test::read_all(dir / "model.out");
    const std::string log = test::read_all(dir / "model.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, kBigLoaded))
        << log;
    EXPECT_EQ(m[3].str(), "200000");
    EXPECT_GE(std::stoi(m[2].str()), 2) << "frames must be drawn while the preset's model imports: " << log;
    EXPECT_EQ(log.find("drawing the sphere"), std::string::npos) << "the sphere meanwhile is no failure: " << log;
    std::cout << "[ measured ] " << m[0].str() << "\n";
    fs::remove_all(dir);
}

// A file manager's drop: furlab_xdnd_drop does the XDND exchange with the window named
// furlab and ends once the editor has taken the file (XdndFinished); the model then
// loads as from the browser, and the drop is one undoable edit like it.
TEST(EditorWindow, AMeshFileDroppedOnTheWindowLoadsIt) {
    const fs::path dir = test::fresh_dir("editor-drop");
    test::write_bytes(dir / "dropped torus.obj", test::torus_obj(64, 32, true));
    const std::string drop = drop_file(dir / "dropped torus.obj");
    ASSERT_EQ(session(dir, "wait_frames 2 || exit 1\n" + shot(1) + drop +
                               R"(wait_for 'furlab-event: model-loaded dropped torus.obj' || exit 1
wait_for 'furlab-event: model first frame' || exit 1
)" + shot(2) + R"(xdotool key ctrl+z
wait_frames 3 || exit 1
)"),
              0)
        << test::read_all(dir / "model.out");
    const std::string log = test::read_all(dir / "model.log");
    const std::vector<Image> shots = pictures(dir, log);
    ASSERT_EQ(shots.size(), 2u) << log;
    EXPECT_NE(shots[0].rgba, shots[1].rgba) << "the dropped torus must look different from the sphere";
    EXPECT_NE(log.find("(4096 triangles"), std::string::npos) << log;
    EXPECT_NE(test::read_all(dir / "furlab" / "recent_models.json").find((dir / "dropped torus.obj").string()),
              std::string::npos);
    fs::remove_all(dir);
}

// Two mesh files are two models: Ctrl+Z from the second back to the first (already
// loaded, so nothing imports) frames the first again, as choosing it did.
TEST(EditorWindow, UndoingBackToAnotherMeshFileFramesIt) {
    const fs::path dir = test::fresh_dir("editor-two-files");
    test::write_bytes(dir / "a.obj", test::torus_obj(32, 16, true));
    test::write_bytes(dir / "b.obj", test::torus_obj(48, 24, true));
    ASSERT_EQ(session(dir, "wait_frames 2 || exit 1\n" + drop_file(dir / "a.obj") +
                               "wait_for 'furlab-event: model first frame' || exit 1\n"
                               "wait_count 'furlab-event: view framed' 2 || exit 1\n" +
                               drop_file(dir / "b.obj") +
                               "wait_count 'furlab-event: model first frame' 2 || exit 1\n"
                               "wait_count 'furlab-event: view framed' 3 || exit 1\n"
                               "xdotool key ctrl+z\n"
                               "wait_count 'furlab-event: view framed' 4 || exit 1\n"),
              0)
        << test::read_all(dir / "model.out");
    fs::remove_all(dir);
}

// A colour map saved again by the paint program while the editor runs shows with no
// input: the editor looks at the maps' files on a timer and draws again.
TEST(EditorWindow, AColourMapSavedAgainShowsWithoutInput) {
    const fs::path dir = test::fresh_dir("editor-map");
    auto write_map = [&](const std::string& name, uint8_t r, uint8_t g) {
        Image img;
        img.width = img.height = 16;
        img.rgba.assign(16 * 16 * 4, 255);
        for (size_t i = 0; i < img.rgba.size(); i += 4) {
            img.rgba[i] = r;
            img.rgba[i + 1] = g;
            img.rgba[i + 2] = 30;
        }
        std::string err;
        EXPECT_TRUE(write_png((dir / name).string(), img, err)) << err;
    };
    write_map("colour.png", 255, 30);
    write_map("green.png", 30, 255);
    // The green one copied over the red (its time set past the red's, as a later save
    // has, whatever the file system's clock resolution); then the editor's frames for
    // a second of its own clock, no key or pointer.
    ASSERT_EQ(test::editor_session(dir, "map", kArgs + " --set color_map=" + (dir / "colour.png").string(),
                                   "wait_frames 2 || exit 1\n" + shot(1) + R"sh(T=$(stat -c %Y colour.png)
cp green.png colour.png
touch -d "@$((T + 2))" colour.png
wait_editor_seconds 1 || exit 1
)sh" + shot(2)),
              0)
        << test::read_all(dir / "map.out");
    const std::vector<Image> shots = pictures(dir, test::read_all(dir / "map.log"));
    ASSERT_EQ(shots.size(), 2u);
    auto green_over_red = [](const Image& img) {
        double r = 0, g = 0;
        for (size_t i = 0; i < img.rgba.size(); i += 4) {
            r += img.rgba[i];
            g += img.rgba[i + 1];
        }
        return g / std::max(r, 1.0);
    };
    EXPECT_GT(green_over_red(shots[1]), 1.5 * green_over_red(shots[0]))
        << green_over_red(shots[0]) << " -> " << green_over_red(shots[1]);
}
