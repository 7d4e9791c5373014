// untrusted_files_window_test.cpp: files the editor did not write itself, in a real
// window under Xvfb (issue #23): a preset dropped on the window whose model lies
// outside its folder ("../models/cat.obj") names it in the status line before the
// model is read, and the import then starts as for any preset; a session.json with a
// camera at distance 0 starts with the default camera and says which value it refused.
// Every step waits for the editor's --test-events lines (editor_session.hpp).
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include <gtest/gtest.h>

using namespace furlab;
namespace fs = std::filesystem;

TEST(EditorWindow, ADroppedPresetNamesTheFilesOutsideItsFolderBeforeReadingThem) {
    const fs::path dir = test::fresh_dir("editor-outside");
    fs::create_directories(dir / "models");
    fs::create_directories(dir / "look");
    test::write_bytes(dir / "models" / "cat.obj", test::torus_obj(32, 16, true));
    test::write_bytes(dir / "look" / "cat.json",
                      R"({"format": "furlab-preset", "version": 1, "params": {"model": "../models/cat.obj"}})");
    const std::string drop =
        std::string("\"") + FURLAB_TEST_XDND_DROP + "\" furlab '" + (dir / "look" / "cat.json").string() + "' || exit 1\n";
    ASSERT_EQ(test::editor_session(dir, "outside", "--size 800x600", "wait_frames 2 || exit 1\n" + drop + R"(
wait_for 'furlab-event: model-loaded cat.obj' || exit 1
)"),
              0)
        << test::read_all(dir / "outside.out");
    const std::string log = test::read_all(dir / "outside.log");
    const size_t said = log.find("furlab-event: preset reads outside its folder: cat.json reads files outside its "
                                 "folder: model \"../models/cat.obj\"");
    const size_t loading = log.find("furlab-event: model-loading cat.obj");
    ASSERT_NE(said, std::string::npos) << log;
    ASSERT_NE(loading, std::string::npos) << log;
    EXPECT_LT(said, loading) << "named before the model is read: " << log;
    // stderr has the loader's warning in full.
    EXPECT_NE(log.find("/params/model: \"../models/cat.obj\" lies outside the preset's folder"), std::string::npos)
        << log;
    fs::remove_all(dir);
}

TEST(EditorWindow, ASessionCameraAtDistanceZeroIsRefusedAndSaid) {
    const fs::path dir = test::fresh_dir("editor-bad-camera");
    fs::create_directories(dir / "furlab");
    const std::string look = R"({"format": "furlab-preset", "version": 1, "params": {}})";
    test::write_bytes(dir / "furlab" / "session.json",
                      R"({"format": "furlab-session", "preset_name": "untitled", "preset_path": "",
        "camera": {"target": [0, 0, 0], "yaw": 0.5, "pitch": 0.2, "distance": 0},
        "look": )" + look + R"(, "saved": )" + look + "}");
    ASSERT_EQ(test::editor_session(dir, "camera", "--size 800x600", "wait_frames 2 || exit 1\n"), 0)
        << test::read_all(dir / "camera.out");
    const std::string log = test::read_all(dir / "camera.log");
    EXPECT_NE(log.find("furlab: warning: " + (dir / "furlab" / "session.json").string() +
                       ": camera/distance: 0 refused (expected a distance of 0.001 to 10000); the default camera is used"),
              std::string::npos)
        << log;
    fs::remove_all(dir);
}
