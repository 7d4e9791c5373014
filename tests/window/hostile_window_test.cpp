// hostile_window_test.cpp: the editor with a hostile model in its saved state, in a real
// window under Xvfb. A session.json naming a file that crashes assimp (a glTF whose
// nodes chain 20,000 deep) used to crash the editor on every start, printing nothing;
// the import now runs in the worker process, so the editor starts, says what happened
// and draws the sphere; quitting while a model imports kills the worker. Waits for
// the editor's --test-events lines, never for a time.
#include "tests/hostile_files.hpp"
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include <gtest/gtest.h>

using namespace furlab;
namespace fs = std::filesystem;

TEST(EditorWindow, ASessionNamingACrashingModelStartsAndDrawsTheSphere) {
    const fs::path dir = test::fresh_dir("editor-hostile-session");
    const fs::path model = dir / "crash.gltf";
    test::write_bytes(model, test::chained_gltf(20000));
    const std::string look = R"({"format": "furlab-preset", "version": 1, "name": "cat", "params": {"model": ")" +
                             model.string() + R"("}})";
    fs::create_directories(dir / "furlab");
    test::write_bytes(dir / "furlab" / "session.json",
                      R"({"format": "furlab-session", "written_at": 0, "preset_name": "cat", "preset_path": "",
"camera": {"target": [0, 0, 0], "yaw": 0.5, "pitch": 0.3, "distance": 4},
"look": )" + look + R"(, "saved": )" + look + "}\n");
    ASSERT_EQ(test::editor_session(dir, "hostile", "--size 800x600", R"(wait_for 'furlab-event: model-failed' || exit 1
wait_frames 3 || exit 1
)"),
              0)
        << test::read_all(dir / "hostile.out");
    const std::string log = test::read_all(dir / "hostile.log");
    const size_t failed = log.find("furlab-event: model-failed " + model.string() + ": the importer");
    ASSERT_NE(failed, std::string::npos) << log;
    const std::string line = log.substr(failed, log.find('\n', failed) - failed);
    EXPECT_TRUE(line.find("crashed (SIGSEGV)") != std::string::npos ||
                line.find("stopped without an answer") != std::string::npos)
        << line;
    EXPECT_NE(log.find("drawing the sphere"), std::string::npos) << log;
    EXPECT_NE(log.find("furlab-event: frame ", failed), std::string::npos) << "frames after the failure: " << log;
    fs::remove_all(dir);
}

// Quitting while a model imports: the editor ends (within the session's 60 s; it used
// to freeze when the loader was blocked) with the import unfinished, and leaves no
// importer running (Cancel and quitting kill the worker; none is orphaned).
TEST(EditorWindow, QuittingDuringAnImportKillsTheWorker) {
    const fs::path dir = test::fresh_dir("editor-quit-import");
    // 1,000,000 triangles: seconds of import even on a fast machine, so the quit comes first.
    test::write_bytes(dir / "big.obj", test::blob_obj(1000, 501));
    ASSERT_EQ(test::editor_session(dir, "quit", "--size 800x600 --model '" + (dir / "big.obj").string() + "'",
                                   "wait_for 'furlab-event: model-loading big.obj' || exit 1\n"),
              0)
        << test::read_all(dir / "quit.out");
    const std::string log = test::read_all(dir / "quit.log");
    EXPECT_EQ(log.find("furlab-event: model-loaded big.obj"), std::string::npos)
        << "the quit came before the import ended; the test proves nothing: " << log;
    // The worker is the editor's child: with the editor gone, none may be left.
    // ("[_]": the shell running pgrep holds the pattern itself, but not what it matches.)
    EXPECT_NE(test::run("pgrep -f '[_]_import-mesh " + (dir / "big.obj").string() + "' > /dev/null"), 0)
        << "an import worker outlived the editor";
    fs::remove_all(dir);
}
