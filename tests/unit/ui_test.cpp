// ui_test.cpp: the parameter panel without a window: an ImGui context with a display
// size and a built font atlas, driven by synthetic mouse and keyboard input. Every
// field of the table has its widget; a drag changes a value and stays in its range;
// reset restores the default; undo and redo walk the history one edit at a time.
#include "ui/edit_history.hpp"
#include "ui/param_panel.hpp"
#include "ui/quit_dialog.hpp"

#include "tests/imgui_context.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <set>

using namespace furlab;

namespace {

class PanelTest : public ::testing::Test {
protected:
    void SetUp() override {
        test::create_imgui_context(ImVec2(1200, 3000));
        ImGuiIO& io = ImGui::GetIO();
        io.KeyMap[ImGuiKey_Z] = 'Z';
        io.KeyMap[ImGuiKey_Y] = 'Y';
        frame();
    }
    void TearDown() override { ImGui::DestroyContext(); }

    // One frame of the panel, as the editor draws it.
    void frame() {
        ImGui::NewFrame();
        handle_undo_keys(params, state, history);
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(1100, 2950));
        ImGui::Begin("panel");
        draw_param_widgets(params, state);
        draw_shader_param_widgets(params, shader_decls, {}, state);
        ImGui::End();
        commit_edits(params, state, history);
        ImGui::Render();
    }
    void mouse(ImVec2 pos, int button = -1, bool down = false) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = pos;
        if (button >= 0) io.MouseDown[button] = down;
        frame();
    }
    // Press on `from`, move in steps to `to`, release.
    void drag(ImVec2 from, ImVec2 to) {
        mouse(from);
        mouse(from, 0, true);
        for (int i = 1; i <= 8; ++i)
            mouse(ImVec2(from.x + (to.x - from.x) * i / 8, from.y + (to.y - from.y) * i / 8), 0, true);
        mouse(to, 0, false);
        frame();
    }
    void key(int k, bool ctrl, bool shift) {
        ImGuiIO& io = ImGui::GetIO();
        io.KeyCtrl = ctrl;
        io.KeyShift = shift;
        io.KeysDown[k] = true;
        frame();
        io.KeysDown[k] = false;
        io.KeyCtrl = io.KeyShift = false;
        frame();
    }

    Look params;
    PanelState state;
    EditHistory history;
    std::vector<ShaderParamDecl> shader_decls;
};

}  // namespace

TEST_F(PanelTest, EveryFieldHasItsWidget) {
    std::set<std::string> drawn(state.drawn.begin(), state.drawn.end());
    for (const FieldInfo& f : fields()) {
        EXPECT_TRUE(drawn.count(std::string(f.key))) << f.key << " has no widget";
        ASSERT_TRUE(state.rects.count(std::string(f.key)));
        const WidgetRect& r = state.rects[std::string(f.key)];
        EXPECT_GT(r.max.x - r.min.x, 10.0f) << f.key;
    }
    EXPECT_EQ(drawn.size(), fields().size()) << "no shader parameters declared: none drawn";
    std::set<std::string> groups;
    for (const FieldInfo& f : fields()) groups.insert(std::string(f.group));
    EXPECT_EQ(state.group_rects.size(), groups.size());
}

TEST_F(PanelTest, DragChangesValueWithinRangeAsOneUndoStep) {
    const WidgetRect r = state.rects["shells"];
    ImVec2 c = r.center();
    drag(c, ImVec2(c.x + 120, c.y));
    EXPECT_GT(params.view.shells, 30);
    EXPECT_LE(params.view.shells, 256);
    EXPECT_EQ(history.size(), 1u) << "a whole drag is one step";
    const int dragged = params.view.shells;

    // Far past the end of the field: clamped to the range. Half a second first: a
    // second press at the same place sooner is a double-click, which types the value.
    for (int i = 0; i < 30; ++i) frame();
    drag(ImVec2(c.x, c.y), ImVec2(c.x + 5000, c.y));
    EXPECT_EQ(params.view.shells, 256);
    EXPECT_EQ(history.size(), 2u);

    key('Z', true, false);  // undo
    EXPECT_EQ(params.view.shells, dragged);
    key('Z', true, false);
    EXPECT_EQ(params.view.shells, 30);
    key('Z', true, false);  // nothing more to undo
    EXPECT_EQ(params.view.shells, 30);
    key('Z', true, true);   // Ctrl+Shift+Z: redo
    EXPECT_EQ(params.view.shells, dragged);
    key('Y', true, false);  // Ctrl+Y: redo
    EXPECT_EQ(params.view.shells, 256);
    EXPECT_EQ(history.size(), 2u);
}

TEST_F(PanelTest, FloatSliderDragStaysInRange) {
    const WidgetRect r = state.rects["sharpness"];
    drag(r.center(), ImVec2(r.min.x - 3000, r.center().y));
    EXPECT_FLOAT_EQ(params.coats[0].sharpness, static_cast<float>(find_field("sharpness")->min));
}

TEST_F(PanelTest, RightClickResetsToDefault) {
    params.coats[0].frequency = 900.0f;
    frame();
    frame();
    EXPECT_EQ(history.size(), 1u);
    ImVec2 c = state.rects["frequency"].center();
    mouse(c);
    mouse(c, 1, true);
    mouse(c, 1, false);
    frame();
    // The context menu opens at the mouse; its only item is the first row.
    ImVec2 item(c.x + 30, c.y + 15);
    mouse(item);
    mouse(item, 0, true);
    mouse(item, 0, false);
    frame();
    EXPECT_FLOAT_EQ(params.coats[0].frequency, default_params().coats[0].frequency);
    EXPECT_EQ(history.size(), 2u) << "a reset is an undo step";
    key('Z', true, false);
    EXPECT_FLOAT_EQ(params.coats[0].frequency, 900.0f);
}

TEST_F(PanelTest, ResetGroupRestoresOnlyThatGroup) {
    params.coats[0].ambient = 1.9f;
    params.coats[0].specular = 0.0f;
    params.view.shells = 12;
    reset_group(params, "lighting");
    EXPECT_FLOAT_EQ(params.coats[0].ambient, default_params().coats[0].ambient);
    EXPECT_FLOAT_EQ(params.coats[0].specular, default_params().coats[0].specular);
    EXPECT_EQ(params.view.shells, 12);
}

TEST(EditHistory, BranchesAndLimits) {
    EditHistory h(3);
    Look a, b = a, c = a;
    b.view.shells = 5;
    c.view.shells = 7;
    h.record(a, a);  // no change, no step
    EXPECT_EQ(h.size(), 0u);
    h.record(a, b);
    h.record(b, c);
    Look p = c;
    EXPECT_TRUE(h.undo(p));
    EXPECT_EQ(p.view.shells, 5);
    // A new edit after an undo drops the redo branch.
    Look d = p;
    d.view.shells = 9;
    h.record(p, d);
    EXPECT_FALSE(h.can_redo());
    EXPECT_EQ(h.size(), 2u);
    for (int i = 0; i < 5; ++i) {
        Look e = d;
        e.view.shells = 20 + i;
        h.record(d, e);
        d = e;
    }
    EXPECT_EQ(h.size(), 3u);  // the limit
}

TEST_F(PanelTest, ShaderDeclaredParameterGetsASliderAndUndo) {
    std::vector<ShaderParamIssue> issues;
    shader_decls = parse_shader_params("uniform float u_curl; // @param min=0 max=2 default=0.5 label=\"Curl\"\n",
                                       "x.frag", issues);
    frame();
    ASSERT_TRUE(state.rects.count("u_curl")) << "declared in the shader, drawn with no C++ change";
    const WidgetRect r = state.rects["u_curl"];
    drag(r.center(), ImVec2(r.max.x + 3000, r.center().y));
    ASSERT_EQ(params.shader_params.count("u_curl"), 1u);
    EXPECT_FLOAT_EQ(params.shader_params["u_curl"].numbers[0], 2.0f) << "clamped to max";
    EXPECT_EQ(history.size(), 1u);
    key('Z', true, false);
    EXPECT_EQ(params.shader_params.count("u_curl"), 0u) << "undo restores the look without it";
}

// The panel in two parts, as the editor draws it: the "scene" group (the model) first,
// then every other group, below something else. Every field is drawn once, the scene's
// above all the others, and a search with no match says so once.
TEST(PanelParts, TheSceneGroupFirstThenTheRestDrawEveryFieldOnce) {
    test::create_imgui_context(ImVec2(1200, 3000));
    Look params;
    PanelState state;
    auto frame = [&] {
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(1100, 2950));
        ImGui::Begin("panel");
        draw_param_widgets(params, state, {ParamPart::only, "scene"});
        ImGui::TextUnformatted("the presets go here");
        draw_param_widgets(params, state, {ParamPart::all_but, "scene"});
        ImGui::End();
        ImGui::Render();
    };
    frame();
    frame();
    std::multiset<std::string> drawn(state.drawn.begin(), state.drawn.end());
    for (const FieldInfo& f : fields()) EXPECT_EQ(drawn.count(std::string(f.key)), 1u) << f.key;
    ASSERT_EQ(state.drawn.size(), fields().size());
    ASSERT_TRUE(state.rects.count("model"));
    float lowest_scene = 0, highest_other = 1e9f;
    for (const FieldInfo& f : fields()) {
        const WidgetRect& r = state.rects[std::string(f.key)];
        if (f.group == "scene") lowest_scene = std::max(lowest_scene, r.max.y);
        else highest_other = std::min(highest_other, r.min.y);
    }
    EXPECT_LT(lowest_scene, highest_other) << "the scene group is not above the others";
    ImGui::DestroyContext();
}

// The quit dialog says what is true of the look: it used to tell a library look with
// changes that it "is not saved to a preset of yours".
TEST(QuitDialogText, SaysWhereTheLookCameFrom) {
    QuitDialogState s;
    EXPECT_EQ(unsaved_look_text(s), "");
    s.look_unsaved = true;
    s.look_name = "untitled";
    EXPECT_EQ(unsaved_look_text(s), "The look has never been saved to a preset. To save it, name it:");
    s.look_name = "Short tabby";
    EXPECT_EQ(unsaved_look_text(s), "The look has changes to the library preset Short tabby, which stays as it is. To "
                                    "keep them, save them as a preset of yours; name it:");
    s.look_has_file = true;
    s.look_name = "my cat";
    EXPECT_EQ(unsaved_look_text(s), "The look has changes not saved to its preset, my cat.");
}
