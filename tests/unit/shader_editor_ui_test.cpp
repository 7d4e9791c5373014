// shader_editor_ui_test.cpp: the shader editor window without a real window: an ImGui
// context driven by synthetic mouse and keyboard input. Choosing a file asks the app
// to open it; typing edits the buffer and marks it unsaved; Ctrl+S saves only when
// the editor has the focus; Revert asks before dropping edits; a file changed on disk
// under unsaved edits offers both versions; a listed problem opens its line. And the
// quit dialog: it offers to save shader edits only when there are some.
#include "ui/quit_dialog.hpp"
#include "ui/shader_editor_panel.hpp"

#include "tests/imgui_context.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cstdio>

using namespace furlab;

namespace {

class EditorPanel : public ::testing::Test {
protected:
    void SetUp() override {
        test::create_imgui_context(ImVec2(1200, 800));
        ImGuiIO& io = ImGui::GetIO();
        io.KeyMap[ImGuiKey_End] = 269;  // GLFW's codes, as the backend maps them
        io.KeyMap[ImGuiKey_Home] = 268;
        io.KeyMap[ImGuiKey_DownArrow] = 264;
        for (const char* name : {"lighting.glsl", "shell.frag"}) {
            ShaderDocument d;
            d.name = name;
            d.path = std::string("/shaders/") + name;
            state.docs.push_back(d);
        }
        frame();
    }
    void TearDown() override { ImGui::DestroyContext(); }

    ShaderEditorAction frame(bool save = false) {
        ImGui::NewFrame();
        // A second window, to take the focus away from the editor.
        ImGui::SetNextWindowPos(ImVec2(900, 600));
        ImGui::SetNextWindowSize(ImVec2(200, 100));
        ImGui::Begin("other");
        ImGui::Text("elsewhere");
        ImGui::End();
        ShaderEditorAction a = draw_shader_editor(state, save, &open);
        ImGui::Render();
        return a;
    }
    // A click; returns the first action the frames of the click produced.
    ShaderEditorAction click(ImVec2 pos) {
        ImGuiIO& io = ImGui::GetIO();
        ShaderEditorAction got;
        auto keep = [&](ShaderEditorAction a) {
            if (got.kind == ShaderEditorAction::none) got = a;
        };
        io.MousePos = pos;
        keep(frame());
        io.MouseDown[0] = true;
        keep(frame());
        io.MouseDown[0] = false;
        keep(frame());
        return got;
    }
    ShaderEditorAction click(const std::string& rect) {
        EXPECT_TRUE(state.rects.count(rect)) << rect << " not drawn";
        return click(state.rects[rect].center());
    }
    void open_doc(int i, const std::string& text) {
        ShaderDocument& d = state.docs[static_cast<size_t>(i)];
        d.loaded = true;
        d.text = d.disk = text;
        state.current = i;
        frame();
    }
    void key(int k, bool ctrl) {
        ImGuiIO& io = ImGui::GetIO();
        io.KeyCtrl = ctrl;
        io.KeysDown[k] = true;
        frame();
        io.KeysDown[k] = false;
        io.KeyCtrl = false;
        frame();
        frame();  // a scroll set in one frame shows in the next
    }
    ShaderEditorState state;
    bool open = true;
};

}  // namespace

TEST_F(EditorPanel, ChoosingAFileAsksToOpenIt) {
    ShaderEditorAction a = click("file:shell.frag");
    EXPECT_EQ(a.kind, ShaderEditorAction::open);
    EXPECT_EQ(a.doc, 1);
    EXPECT_EQ(state.current, 1);
}

TEST_F(EditorPanel, TypingEditsAndCtrlSSavesOnlyWithFocus) {
    open_doc(0, "vec3 light() { return vec3(1); }\n");
    ASSERT_TRUE(state.rects.count("text"));
    const WidgetRect r = state.rects["text"];
    click(ImVec2(r.min.x + 4, r.min.y + 6));  // into the text, line 1
    ImGui::GetIO().AddInputCharacter('x');
    frame();
    EXPECT_TRUE(state.text_active);
    EXPECT_TRUE(state.docs[0].dirty());
    EXPECT_NE(state.docs[0].text.find('x'), std::string::npos);
    EXPECT_EQ(state.docs[0].text.size(), state.docs[0].disk.size() + 1);
    ShaderEditorAction a = frame(/*save=*/true);
    EXPECT_EQ(a.kind, ShaderEditorAction::save);
    EXPECT_EQ(a.doc, 0);

    click(ImVec2(1000, 650));  // the other window takes the focus
    EXPECT_FALSE(state.focused);
    EXPECT_EQ(frame(/*save=*/true).kind, ShaderEditorAction::none) << "Ctrl+S elsewhere is not ours";
    EXPECT_EQ(click("save").kind, ShaderEditorAction::save) << "the button saves anyway";
}

TEST_F(EditorPanel, RevertAsksBeforeDroppingEdits) {
    open_doc(1, "void main() {}\n");
    EXPECT_EQ(click("revert").kind, ShaderEditorAction::revert) << "nothing to lose: no question";
    state.docs[1].text += "// edit\n";
    EXPECT_EQ(click("revert").kind, ShaderEditorAction::none);
    EXPECT_TRUE(state.confirm_revert);
    EXPECT_EQ(click("revert_cancel").kind, ShaderEditorAction::none);
    EXPECT_FALSE(state.confirm_revert);
    click("revert");
    EXPECT_EQ(click("revert_confirm").kind, ShaderEditorAction::revert);
}

TEST_F(EditorPanel, ChangedOnDiskUnderEditsOffersBoth) {
    open_doc(0, "a\n");
    state.docs[0].text = "mine\n";
    state.docs[0].disk_changed = "theirs\n";
    frame();
    EXPECT_EQ(click("take_disk").kind, ShaderEditorAction::take_disk);
    EXPECT_EQ(click("keep_mine").kind, ShaderEditorAction::keep_mine);
}

TEST_F(EditorPanel, MarkedLinesAndAClickOnAProblem) {
    open_doc(0, "line1\nline2\nline3\n");
    state.marks = {{"/shaders/shell.frag", 2, "error: 'x' : undeclared identifier"},
                   {"/shaders/lighting.glsl", 3, "error: syntax error"},
                   {"/shaders/lighting.glsl", 3, "error: another on the same line"}};
    EXPECT_EQ(marked_lines(state.marks, "/shaders/lighting.glsl"), std::vector<int>{3});
    frame();
    ShaderEditorAction a = click("mark:0");
    EXPECT_EQ(state.current, 1) << "the problem's file is chosen";
    EXPECT_EQ(a.kind, ShaderEditorAction::open) << "and opened, as it was not yet";
    EXPECT_EQ(state.scroll_to_line, 2);
    state.docs[1].loaded = true;
    state.docs[1].text = state.docs[1].disk = "a\nb\n";
    frame();
    EXPECT_EQ(state.scroll_to_line, 0) << "scrolled there";
}

TEST_F(EditorPanel, TheViewFollowsTheCaret) {
    std::string text;
    for (int i = 1; i <= 200; ++i) text += "float line" + std::to_string(i) + " = 1.0;\n";
    open_doc(0, text);
    const WidgetRect r = state.rects["text"];
    click(ImVec2(r.min.x + 4, r.min.y + 6));
    ASSERT_TRUE(state.text_active);
    EXPECT_EQ(state.first_visible_line, 1);
    ASSERT_LT(state.last_visible_line, 150) << "the test needs a file longer than the view";
    key(269, /*ctrl=*/true);  // Ctrl+End: the end of the text
    EXPECT_EQ(state.caret_line, 201);
    EXPECT_LE(state.first_visible_line, 201);
    EXPECT_GE(state.last_visible_line, 200) << "the caret's line is in view";
    key(268, /*ctrl=*/true);  // Ctrl+Home
    EXPECT_EQ(state.caret_line, 1);
    EXPECT_EQ(state.first_visible_line, 1);
    // A problem on line 120, clicked in the list: the view goes there.
    state.marks = {{state.docs[0].path, 120, "error: here"}};
    frame();
    click("mark:0");
    frame();
    frame();
    EXPECT_LE(state.first_visible_line, 120);
    EXPECT_GE(state.last_visible_line, 120);
}

// The bar between the files and the code drags: the code gets the room the list
// gives up, and a double-click fits the list to the names again.
TEST_F(EditorPanel, TheBarBesideTheFilesGivesTheCodeMoreRoom) {
    open_doc(0, "vec3 light() { return vec3(1); }\n");
    ASSERT_TRUE(state.rects.count("splitter") && state.rects.count("code_area") && state.rects.count("files"));
    const float files_before = state.rects["files"].max.x - state.rects["files"].min.x;
    const float code_before = state.rects["code_area"].max.x - state.rects["code_area"].min.x;
    ImGuiIO& io = ImGui::GetIO();
    click("file_line");  // focused, the window must not need a scrollbar
    frame();
    EXPECT_TRUE(state.focused);
    EXPECT_FALSE(ImGui::FindWindowByName("Shader editor")->ScrollbarY) << "the window scrolls for nothing";
    const ImVec2 from = state.rects["splitter"].center();
    io.MousePos = from;
    frame();
    io.MouseDown[0] = true;
    frame();
    for (int step = 1; step <= 4; ++step) {  // dragged 80 px to the left
        io.MousePos = ImVec2(from.x - 20.0f * static_cast<float>(step), from.y);
        frame();
    }
    io.MouseDown[0] = false;
    frame();
    frame();
    const float files_after = state.rects["files"].max.x - state.rects["files"].min.x;
    const float code_after = state.rects["code_area"].max.x - state.rects["code_area"].min.x;
    EXPECT_NEAR(files_after, std::max(40.0f, files_before - 80.0f), 2.0f);
    EXPECT_NEAR(code_after - code_before, files_before - files_after, 2.0f) << "the code takes the room";
    // Double-click: back to the names' width.
    const ImVec2 bar = state.rects["splitter"].center();
    for (int i = 0; i < 2; ++i) {
        io.MousePos = bar;
        io.MouseDown[0] = true;
        frame();
        io.MouseDown[0] = false;
        frame();
    }
    frame();
    EXPECT_NEAR(state.rects["files"].max.x - state.rects["files"].min.x, files_before, 1.0f);
}

// In a narrow window the file's row keeps the caret's line and cuts the path from the
// front: nothing of it runs past the window's edge.
TEST_F(EditorPanel, TheFileRowFitsANarrowWindow) {
    state.docs[0].path = "/home/artist/.local/share/furlab/shaders/my-shaders/a/long/way/down/lighting.glsl";
    open_doc(0, "x\n");
    state.docs[0].text += "y";  // unsaved
    ImGui::SetNextWindowSize(ImVec2(380, 400), ImGuiCond_Always);
    frame();
    frame();
    ASSERT_TRUE(state.rects.count("file_line"));
    EXPECT_LE(state.rects["file_line"].max.x, state.window.max.x) << "the row runs past the window";
    ImGui::SetNextWindowSize(ImVec2(1100, 400), ImGuiCond_Always);
    frame();
    frame();
    EXPECT_LE(state.rects["file_line"].max.x, state.window.max.x);
}

namespace {

class QuitTest : public ::testing::Test {
protected:
    void SetUp() override {
        test::create_imgui_context(ImVec2(1200, 800));
    }
    void TearDown() override { ImGui::DestroyContext(); }
    QuitChoice frame() {
        ImGui::NewFrame();
        QuitChoice c = draw_quit_dialog(state);
        ImGui::Render();
        return c;
    }
    QuitChoice click(const std::string& rect) {
        EXPECT_TRUE(state.rects.count(rect)) << rect;
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = state.rects[rect].center();
        QuitChoice got = QuitChoice::none;
        for (bool down : {false, true, false}) {
            io.MouseDown[0] = down;
            QuitChoice c = frame();
            if (got == QuitChoice::none) got = c;
        }
        return got;
    }
    QuitDialogState state;
};

}  // namespace

TEST_F(QuitTest, OffersToSaveShaderEditsAndCanBeCancelled) {
    state.open = true;
    state.shader_files = {"lighting.glsl"};
    frame();
    frame();
    EXPECT_TRUE(state.rects.count("save_and_quit"));
    EXPECT_EQ(click("cancel"), QuitChoice::cancel);
    EXPECT_FALSE(state.open);
    frame();
    EXPECT_TRUE(state.rects.empty()) << "closed";
    state.open = true;
    frame();
    frame();
    EXPECT_EQ(click("save_and_quit"), QuitChoice::save_and_quit);
}

// An untitled look can be saved from the dialog, once it has a name; until then
// "Save and quit" asks for one instead of quitting.
TEST_F(QuitTest, AnUntitledLookIsSavedAndQuitOnceNamed) {
    state.open = true;
    state.look_unsaved = true;
    state.look_name = "untitled";
    frame();
    frame();
    EXPECT_EQ(click("save_and_quit"), QuitChoice::none) << "saved a look with no name";
    ASSERT_FALSE(state.messages.empty());
    EXPECT_NE(state.messages[0].find("name"), std::string::npos) << state.messages[0];
    std::snprintf(state.new_name, sizeof state.new_name, "%s", "my fox");
    frame();  // the message moved the buttons down
    frame();
    EXPECT_EQ(click("save_and_quit"), QuitChoice::save_and_quit);
}

TEST_F(QuitTest, ALookWithAFileIsSavedAndQuitOrDropped) {
    state.open = true;
    state.look_unsaved = true;
    state.look_has_file = true;
    state.look_name = "my fox";
    frame();
    frame();
    EXPECT_EQ(click("quit"), QuitChoice::quit);
    state.open = true;
    frame();
    frame();
    EXPECT_EQ(click("save_and_quit"), QuitChoice::save_and_quit);
}

// Escape is Cancel, and the dialog is sized to its text: wider than tall.
TEST_F(QuitTest, EscapeCancelsAndTheDialogFitsItsText) {
    state.open = true;
    state.look_unsaved = true;
    state.look_name = "untitled";
    frame();
    frame();
    const WidgetRect quit = state.rects["quit"];
    ImGuiWindow* w = ImGui::FindWindowByName("Quit furlab?");
    ASSERT_NE(w, nullptr);
    EXPECT_GT(w->Size.x, w->Size.y) << w->Size.x << "x" << w->Size.y;
    EXPECT_LT(w->Size.y, 300.0f);
    EXPECT_GT(quit.max.x, quit.min.x);
    ImGuiIO& io = ImGui::GetIO();
    if (io.KeyMap[ImGuiKey_Escape] < 0) io.KeyMap[ImGuiKey_Escape] = 256;
    io.KeysDown[io.KeyMap[ImGuiKey_Escape]] = true;
    EXPECT_EQ(frame(), QuitChoice::cancel);
    io.KeysDown[io.KeyMap[ImGuiKey_Escape]] = false;
    EXPECT_FALSE(state.open);
}

// Enter keeps the indentation of the line it ends, one level more after a "{".
TEST(ShaderEditorIndent, EnterKeepsTheLinesIndentation) {
    EXPECT_EQ(indent_after_newline("void main() {\n", 14), "    ");
    EXPECT_EQ(indent_after_newline("    float x = 1.0;\n", 19), "    ");
    EXPECT_EQ(indent_after_newline("\tif (a) {  \n", 12), "\t    ");
    EXPECT_EQ(indent_after_newline("x;\n", 3), "");
    EXPECT_EQ(indent_after_newline("a\n    b\n", 8), "    ");
    EXPECT_EQ(indent_after_newline("no newline", 4), "") << "only right after a newline";
    EXPECT_EQ(indent_after_newline("", 0), "");
}
