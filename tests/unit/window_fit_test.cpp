// window_fit_test.cpp: the layout clamp and the parameter search, as the editor uses
// them: a panel saved at 1280x800 comes back inside a 1024x640 window; a window that
// fits stays where it is; the search finds the wind group by "wind", the tip colour
// by two words in any case, and nothing by a word no field has.
#include "params/fur_params.hpp"
#include "ui/param_search.hpp"
#include "ui/window_fit.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace furlab;

TEST(WindowFit, PanelOfABigSessionComesBackInsideASmallWindow) {
    const PanelRect saved{860, 10, 1270, 790};  // the panel of a 1280x800 session
    const PanelRect viewport{0, 0, 1024, 640};
    const PanelRect r = fit_inside(saved, viewport, 10.0f);
    EXPECT_GE(r.x0, 10.0f);
    EXPECT_GE(r.y0, 10.0f);
    EXPECT_LE(r.x1, 1014.0f);
    EXPECT_LE(r.y1, 630.0f);
    EXPECT_FLOAT_EQ(r.x1 - r.x0, 410.0f) << "wide enough already: only moved";
    EXPECT_FLOAT_EQ(r.y1 - r.y0, 620.0f) << "too tall: shrunk to the room there is";
}

TEST(WindowFit, AWindowThatFitsIsLeftAloneAndATinyViewportIsFilled) {
    const PanelRect w{100, 50, 400, 300};
    const PanelRect r = fit_inside(w, {0, 0, 1280, 800}, 10.0f);
    EXPECT_FLOAT_EQ(r.x0, 100.0f);
    EXPECT_FLOAT_EQ(r.y0, 50.0f);
    EXPECT_FLOAT_EQ(r.x1, 400.0f);
    EXPECT_FLOAT_EQ(r.y1, 300.0f);
    const PanelRect tiny = fit_inside(w, {0, 0, 100, 60}, 10.0f);
    EXPECT_GE(tiny.x0, 0.0f);
    EXPECT_LE(tiny.x1, 100.0f);
    EXPECT_LE(tiny.y1, 60.0f);
    const PanelRect off_left = fit_inside({-500, -40, -100, 200}, {0, 0, 800, 600});
    EXPECT_FLOAT_EQ(off_left.x0, 0.0f);
    EXPECT_FLOAT_EQ(off_left.y0, 0.0f);
    EXPECT_FLOAT_EQ(off_left.x1, 400.0f);
}

TEST(ParamSearch, WindFindsTheWindGroupAndTwoWordsNarrowIt) {
    std::set<std::string> wind, tip;
    for (const FieldInfo& f : fields()) {
        if (field_matches(f, "wind")) wind.insert(std::string(f.key));
        if (field_matches(f, "TIP col")) tip.insert(std::string(f.key));
        EXPECT_TRUE(field_matches(f, "")) << "an empty search hides nothing";
        EXPECT_TRUE(field_matches(f, "   "));
        EXPECT_FALSE(field_matches(f, "zebra"));
    }
    for (const FieldInfo& f : fields()) {
        if (f.group == "wind and gravity") {
            EXPECT_TRUE(wind.count(std::string(f.key))) << f.key;
        }
    }
    EXPECT_FALSE(wind.count("shells"));
    EXPECT_EQ(tip, std::set<std::string>{"tip_color"});
}
