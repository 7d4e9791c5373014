// number_field_test.cpp: the number field (ui/number_field.hpp): its arithmetic
// (fractions, logarithmic bars, rounding, snapping, stepping) and the widget driven
// with synthetic input in an ImGui context: a drag scrubs a bar's width over the range,
// Shift a tenth as far, Ctrl snaps; a click that does not move, a double-click or
// Enter types; Up and Down step the focused field; Tab moves on to the next, typing.
#include "tests/imgui_context.hpp"
#include "ui/number_field.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

using namespace furlab;

TEST(NumberField, FractionsRoundTripOnLinearAndLogarithmicBars) {
    const NumberSpec lin{0.0, 2.0, false, 3, ""}, log{0.01, 1.0, true, 3, ""};
    EXPECT_DOUBLE_EQ(number_fraction(lin, 0.5), 0.25);
    EXPECT_DOUBLE_EQ(number_fraction(log, 0.1), 0.5) << "a decade is half of two decades";
    EXPECT_NEAR(number_from_fraction(log, 0.5), 0.1, 1e-12);
    EXPECT_DOUBLE_EQ(number_fraction(lin, -4.0), 0.0);
    EXPECT_DOUBLE_EQ(number_fraction(lin, 9.0), 1.0);
    EXPECT_DOUBLE_EQ(number_rounded(lin, 0.12345), 0.123);
    EXPECT_DOUBLE_EQ(number_rounded(lin, 7.0), 2.0);
}

TEST(NumberField, CtrlSnapsToARoundStep) {
    const NumberSpec lin{0.0, 2.0, false, 3, ""}, ints{1.0, 256.0, false, 0, ""}, log{0.001, 1.0, true, 3, ""};
    EXPECT_DOUBLE_EQ(number_snap_step(lin, 0.7), 0.1);  // a twentieth of 2
    EXPECT_DOUBLE_EQ(number_snapped(lin, 0.737), 0.7);
    EXPECT_DOUBLE_EQ(number_snap_step(ints, 40.0), 10.0);
    EXPECT_DOUBLE_EQ(number_snapped(ints, 47.0), 50.0);
    EXPECT_NEAR(number_snapped(log, 0.1234), 0.12, 1e-12) << "two significant digits";
    EXPECT_NEAR(number_snapped(log, 0.00734), 0.007, 1e-12) << "never finer than the decimals";
}

TEST(NumberField, StepsAreHundredthsOfTheBarAndOnesForIntegers) {
    const NumberSpec lin{0.0, 2.0, false, 3, ""}, ints{1.0, 256.0, false, 0, ""}, narrow{0.0, 0.05, false, 3, ""};
    EXPECT_DOUBLE_EQ(number_stepped(lin, 1.0, 1, false), 1.02);
    EXPECT_DOUBLE_EQ(number_stepped(lin, 1.0, -1, true), 0.998);
    EXPECT_DOUBLE_EQ(number_stepped(ints, 30.0, 1, false), 31.0);
    EXPECT_DOUBLE_EQ(number_stepped(ints, 256.0, 1, false), 256.0) << "clamped";
    EXPECT_DOUBLE_EQ(number_stepped(narrow, 0.02, 1, true), 0.021) << "a fine step moves a unit of the last decimal";
    EXPECT_DOUBLE_EQ(number_scrubbed_fraction(0.5, 50.0f, 100.0f, false), 1.0);
    EXPECT_DOUBLE_EQ(number_scrubbed_fraction(0.5, 50.0f, 100.0f, true), 0.55);
}

namespace {
class NumberFieldWidget : public ::testing::Test {
protected:
    void SetUp() override {
        test::create_imgui_context(ImVec2(800, 600));
        ImGuiIO& io = ImGui::GetIO();
        io.KeyMap[ImGuiKey_UpArrow] = 1;
        io.KeyMap[ImGuiKey_DownArrow] = 2;
        io.KeyMap[ImGuiKey_Enter] = 3;
        io.KeyMap[ImGuiKey_Tab] = 4;
        frame();
    }
    void TearDown() override { ImGui::DestroyContext(); }
    void frame() {
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(500, 300));
        ImGui::Begin("fields");
        ImGui::SetNextItemWidth(400);
        number_field("##a", a, spec);
        rect_a = ImRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
        ImGui::SetNextItemWidth(400);
        number_field("##b", b, spec);
        typing_a = ImGui::TempInputIsActive(ImGui::GetID("##a"));
        typing_b = ImGui::TempInputIsActive(ImGui::GetID("##b"));
        ImGui::End();
        ImGui::Render();
    }
    void mouse(ImVec2 pos, bool down) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = pos;
        io.MouseDown[0] = down;
        frame();
    }
    // A press on `from`, a move of dx in 8 steps, a release; half a second of frames
    // after it, so that the next press is no double-click.
    void drag(float dx, bool shift = false, bool ctrl = false) {
        const ImVec2 from = rect_a.GetCenter();
        mouse(from, false);
        mouse(from, true);
        ImGui::GetIO().KeyShift = shift;
        ImGui::GetIO().KeyCtrl = ctrl;
        for (int i = 1; i <= 8; ++i) mouse(ImVec2(from.x + dx * i / 8, from.y), true);
        mouse(ImVec2(from.x + dx, from.y), false);
        ImGui::GetIO().KeyShift = ImGui::GetIO().KeyCtrl = false;
        for (int i = 0; i < 30; ++i) frame();
    }
    // A press and a release at `at` without a move, then a frame.
    void still_click(ImVec2 at) {
        mouse(at, false);
        mouse(at, true);
        mouse(at, false);
        frame();
    }
    void key(int k) {
        ImGui::GetIO().KeysDown[k] = true;
        frame();
        ImGui::GetIO().KeysDown[k] = false;
        frame();
    }
    NumberSpec spec{0.0, 4.0, false, 3, "units"};
    float a = 1.0f, b = 2.0f;
    ImRect rect_a;
    bool typing_a = false, typing_b = false;
};
}  // namespace

TEST_F(NumberFieldWidget, ADragScrubsTheBarsWidthOverTheRangeShiftATenth) {
    const float w = rect_a.GetWidth();
    drag(w / 8);
    EXPECT_NEAR(a, 1.5f, 0.002f) << "an eighth of the bar is an eighth of the range";
    drag(w / 8, true);
    EXPECT_NEAR(a, 1.55f, 0.002f) << "Shift moves a tenth as far";
    drag(-w / 10, false, true);  // to 1.15
    EXPECT_FLOAT_EQ(a, 1.2f) << "Ctrl snaps to the twentieth of the range";
    EXPECT_FLOAT_EQ(b, 2.0f) << "the other field is untouched";
    EXPECT_FALSE(typing_a) << "a drag does not type";
}

TEST_F(NumberFieldWidget, AStillClickTypesAndTabMovesOnToTheNextValue) {
    still_click(rect_a.GetCenter());
    EXPECT_TRUE(typing_a) << "a click that does not move types the value";
    EXPECT_FLOAT_EQ(a, 1.0f);
    key(4);  // Tab
    frame();
    EXPECT_FALSE(typing_a);
    EXPECT_TRUE(typing_b) << "Tab types the next value";
}

TEST_F(NumberFieldWidget, UpAndDownStepTheFocusedValueAndEnterTypesIt) {
    still_click(rect_a.GetCenter());
    ASSERT_TRUE(typing_a);
    key(3);  // Enter: the typed text (unchanged) is taken, the field keeps the focus
    ASSERT_FALSE(typing_a);
    key(1);
    key(1);
    EXPECT_FLOAT_EQ(a, 1.08f) << "two steps of a hundredth of the bar";
    key(2);
    EXPECT_FLOAT_EQ(a, 1.04f);
    EXPECT_FLOAT_EQ(b, 2.0f);
    key(3);
    frame();
    EXPECT_TRUE(typing_a) << "Enter on the focused field types it";
}
