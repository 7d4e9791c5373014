// preview_scale_test.cpp: the editor's preview is drawn smaller only while the
// artist interacts and only when full frames miss the budget (app/editor/preview_scale).
#include "app/editor/preview_scale.hpp"

#include <gtest/gtest.h>

using namespace furlab;

TEST(PreviewScale, FastRendererIsNeverReduced) {
    PreviewScale p;
    for (int i = 0; i < 50; ++i) EXPECT_EQ(p.update(true, i * 0.016, 16.0f), 1.0f);
}

TEST(PreviewScale, SlowRendererShrinksWhileInteractingAndComesBack) {
    PreviewScale p;
    double t = 0;
    // Idle at 300 ms a frame: full size, and the cost is learnt.
    for (int i = 0; i < 5; ++i, t += 0.3) EXPECT_EQ(p.update(false, t, 300.0f), 1.0f);
    EXPECT_NEAR(p.full_frame_ms(), 300.0f, 1e-3f);
    // A drag starts: sqrt(70 / 300) = 0.48, rounded down to a step: 0.45.
    float s = p.update(true, t, 300.0f);
    EXPECT_FLOAT_EQ(s, 0.45f);
    // Kept while the drag lasts, whatever the reduced frames cost.
    for (int i = 0; i < 10; ++i) {
        t += 0.07;
        EXPECT_FLOAT_EQ(p.update(true, t, 65.0f), 0.45f);
    }
    EXPECT_NEAR(p.full_frame_ms(), 300.0f, 1e-3f) << "reduced frames do not change what a full one costs";
    // Released: still reduced for the settle time, then full size.
    t += 0.07;
    EXPECT_FLOAT_EQ(p.update(false, t, 65.0f), 0.45f);
    t += 0.4;
    EXPECT_EQ(p.update(false, t, 65.0f), 1.0f);
}

TEST(PreviewScale, VerySlowRendererStopsAtTheSmallestScaleAndCanBeTurnedOff) {
    PreviewScale p;
    p.update(false, 0.0, 5000.0f);
    EXPECT_FLOAT_EQ(p.update(true, 1.0, 5000.0f), p.min_scale);
    p.enabled = false;
    EXPECT_EQ(p.update(true, 1.1, 5000.0f), 1.0f);
}

TEST(PreviewScale, FramesThatDrewNoPreviewTeachNothing) {
    PreviewScale p;
    p.update(false, 0.0, 300.0f);
    // A still look: frames that only draw the panel are fast and say 0.
    for (int i = 1; i <= 20; ++i) p.update(false, i * 0.016, 0.0f);
    EXPECT_NEAR(p.full_frame_ms(), 300.0f, 1e-3f);
    EXPECT_LT(p.update(true, 1.0, 0.0f), 1.0f) << "the first drag of a still look is reduced at once";
}
