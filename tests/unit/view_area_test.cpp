// view_area_test.cpp: the editor centres the model between its side panels
// (ui/view_area).
#include "ui/view_area.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace furlab;

TEST(ViewArea, SpanBetweenTheSidePanels) {
    // The default layout at 1280x800: the parameter panel on the right, the shader
    // editor on the left, the stats overlay (short) in the corner.
    std::vector<PanelRect> panels = {{860, 10, 1270, 790}, {20, 40, 780, 600}, {10, 10, 260, 140}};
    FreeSpan s = free_span(1280, 800, std::span(panels).first(1));
    EXPECT_FLOAT_EQ(s.x0, 0);
    EXPECT_FLOAT_EQ(s.x1, 860);
    EXPECT_NEAR(center_shift(s, 1280), 430.0f / 640.0f - 1.0f, 1e-6f);
    // With a wide editor open too, 80 px are left: less than a fifth, so the whole width.
    s = free_span(1280, 800, panels);
    EXPECT_FLOAT_EQ(s.x0, 0);
    EXPECT_FLOAT_EQ(s.x1, 1280);
    EXPECT_FLOAT_EQ(center_shift(s, 1280), 0.0f);
    // A narrower editor leaves room: the model goes in the middle of what is left.
    panels[1] = {20, 40, 500, 600};
    s = free_span(1280, 800, panels);
    EXPECT_FLOAT_EQ(s.x0, 500);
    EXPECT_FLOAT_EQ(s.x1, 860);
    EXPECT_NEAR(center_shift(s, 1280), 680.0f / 640.0f - 1.0f, 1e-6f);
}

TEST(ViewArea, ShortOrOffWindowPanelsLeaveTheViewFree) {
    std::vector<PanelRect> panels = {{860, 10, 1270, 60}, {-500, 40, -10, 700}, {1300, 0, 1600, 800}};
    FreeSpan s = free_span(1280, 800, panels);
    EXPECT_FLOAT_EQ(s.x0, 0);
    EXPECT_FLOAT_EQ(s.x1, 1280);
    EXPECT_FLOAT_EQ(center_shift(s, 1280), 0.0f);
}
