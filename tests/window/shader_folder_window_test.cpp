// shader_folder_window_test.cpp: the program's shipped shaders are never written by
// the editor. The editor started on them (no --shaders) with a file open in the
// shader editor: an edit and Ctrl+S copy the folder to the artist's data folder
// ($XDG_DATA_HOME/furlab/shaders/my-shaders), save there and rebuild from the copy,
// saying so; every file of the shipped shaders/ reads the same before and after.
// The script waits for the editor's --test-events lines, never for a fixed time.
#include "tests/test_files.hpp"
#include "tests/window/editor_session.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

// Every file of `dir` and what it holds: compared whole, a checksum that cannot miss.
std::map<std::string, std::string> contents(const fs::path& dir) {
    std::map<std::string, std::string> out;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_regular_file()) out[e.path().filename().string()] = test::read_all(e.path());
    return out;
}

}  // namespace

TEST(EditorWindow, AShaderEditSavesToACopyAndNeverTouchesTheShippedShaders) {
    const fs::path shipped = fs::path(FURLAB_TEST_SOURCE_DIR) / "shaders";
    const std::map<std::string, std::string> before = contents(shipped);
    ASSERT_FALSE(before.empty());
    const fs::path dir = test::fresh_dir("editor-shader-copy");
    ASSERT_EQ(test::editor_session(dir, "copy", "--edit lighting.glsl --size 1000x700", R"(
C=$(grep -m1 'furlab-event: shader code at' "$LOG" | sed 's/.* at //')
xdotool mousemove $C click 1
wait_for 'furlab-event: shader editor focused' || exit 1
xdotool key ctrl+End
xdotool type --delay 40 '// an artist was here'
xdotool key ctrl+s
wait_for 'furlab-event: shaders copied to' || exit 1
wait_for 'shaders reloaded' || exit 1
)"),
              0)
        << test::read_all(dir / "copy.out");
    const std::string log = test::read_all(dir / "copy.log");
    EXPECT_EQ(contents(shipped), before) << "the shipped shaders changed";
    const fs::path copy = dir / "data" / "furlab" / "shaders" / "my-shaders";
    EXPECT_NE(test::read_all(copy / "lighting.glsl").find("// an artist was here"), std::string::npos) << log;
    EXPECT_EQ(contents(copy).size(), before.size()) << "every shader file is copied";
    EXPECT_NE(log.find("your shader edits go to a copy of the shaders: " + copy.string()), std::string::npos) << log;
    EXPECT_NE(log.find("furlab-event: saved " + (copy / "lighting.glsl").string()), std::string::npos) << log;
    fs::remove_all(dir);
}

// Enter in the shader editor keeps the indentation, one level more after a "{".
TEST(EditorWindow, EnterInTheShaderEditorIndentsTheNewLine) {
    const fs::path dir = test::fresh_dir("editor-shader-indent");
    ASSERT_EQ(test::editor_session(dir, "indent", "--edit lighting.glsl --size 1000x700", R"(
C=$(grep -m1 'furlab-event: shader code at' "$LOG" | sed 's/.* at //')
xdotool mousemove $C click 1
wait_for 'furlab-event: shader editor focused' || exit 1
xdotool key ctrl+End Return
xdotool type --delay 40 'void furlab_indent() {'
xdotool key Return
xdotool type --delay 40 'float a = 1.0;'
xdotool key Return
xdotool type --delay 40 '}'
xdotool key ctrl+s
wait_for 'furlab-event: saved ' || exit 1
)"),
              0)
        << test::read_all(dir / "indent.out");
    const std::string text = test::read_all(dir / "data" / "furlab" / "shaders" / "my-shaders" / "lighting.glsl");
    EXPECT_NE(text.find("void furlab_indent() {\n    float a = 1.0;\n    }"), std::string::npos)
        << text.substr(text.size() > 200 ? text.size() - 200 : 0);
}
