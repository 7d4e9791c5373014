// param_parse_test.cpp: `--set key=value` parsing through the field table: every
// type, ranges, and the messages for wrong keys and values.
#include "params/param_parse.hpp"

#include <gtest/gtest.h>

using namespace furlab;

TEST(ParamParse, SetsEachType) {
    Look p;
    EXPECT_TRUE(apply_assignment(p, "shells=12").ok);
    EXPECT_EQ(p.view.shells, 12);
    EXPECT_TRUE(apply_assignment(p, "sharpness=2.5").ok);
    EXPECT_FLOAT_EQ(p.coats[0].sharpness, 2.5f);
    EXPECT_TRUE(apply_assignment(p, "model=teapot").ok);
    EXPECT_EQ(p.scene.model, Model::teapot);
    EXPECT_TRUE(apply_assignment(p, "root_color=0.1,0.2,0.3").ok);
    EXPECT_FLOAT_EQ(p.coats[0].root_color.g, 0.2f);
    EXPECT_TRUE(apply_assignment(p, "light_dir=-1, 0.5 ,0").ok);
    EXPECT_FLOAT_EQ(p.scene.light_dir.x, -1.0f);
    EXPECT_TRUE(apply_assignment(p, "normal_tilt_mode=screen").ok);
    EXPECT_EQ(p.coats[0].normal_tilt_mode, NormalTiltMode::screen);
}

TEST(ParamParse, AcceptsRangeEnds) {
    Look p;
    EXPECT_TRUE(apply_assignment(p, "shells=1").ok);
    EXPECT_TRUE(apply_assignment(p, "shells=256").ok);
    EXPECT_EQ(p.view.shells, 256);
}

TEST(ParamParse, RejectsOutOfRangeAndLeavesValue) {
    Look p;
    ParseResult r = apply_assignment(p, "shells=300");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, "shells: expected an integer in 1..256, got '300'");
    EXPECT_EQ(p.view.shells, 30);
    r = apply_assignment(p, "shells=0");
    EXPECT_FALSE(r.ok);
    r = apply_assignment(p, "sharpness=9");
    EXPECT_EQ(r.error, "sharpness: expected a number in 1.01..4, got '9'");
}

TEST(ParamParse, RejectsWrongTypes) {
    Look p;
    EXPECT_EQ(apply_assignment(p, "shells=thirty").error, "shells: expected an integer in 1..256, got 'thirty'");
    EXPECT_FALSE(apply_assignment(p, "shells=3.5").ok);
    EXPECT_FALSE(apply_assignment(p, "frequency=1e999").ok);
    EXPECT_FALSE(apply_assignment(p, "frequency=nan").ok);
    EXPECT_FALSE(apply_assignment(p, "frequency=100x").ok);
    EXPECT_FALSE(apply_assignment(p, "frequency=").ok);
    // Any other word is a mesh file's path (whether it loads is the renderer's to say).
    EXPECT_EQ(apply_assignment(p, "model=").error, "model: expected one of sphere|teapot or the path of a mesh file, got ''");
    EXPECT_FALSE(apply_assignment(p, "root_color=0.1,0.2").ok);
    EXPECT_FALSE(apply_assignment(p, "root_color=0.1,0.2,0.3,0.4").ok);
    EXPECT_FALSE(apply_assignment(p, "root_color=1.5,0,0").ok);
    EXPECT_FALSE(apply_assignment(p, "light_dir=0,0,0").ok);
    EXPECT_EQ(p.coats[0].root_color, default_params().coats[0].root_color);
}

TEST(ParamParse, UnknownKeySuggestsNearest) {
    Look p;
    ParseResult r = apply_assignment(p, "shell=10");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("unknown parameter 'shell'"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("did you mean 'shells'?"), std::string::npos) << r.error;
    r = apply_assignment(p, "qqqqqqqqqq=1");
    EXPECT_EQ(r.error.find("did you mean"), std::string::npos) << r.error;
}

TEST(ParamParse, MissingEquals) {
    Look p;
    ParseResult r = apply_assignment(p, "shells");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("expected key=value"), std::string::npos);
}

TEST(ParamParse, FormatRoundTripsEveryField) {
    Look changed;
    changed.view.shells = 77;
    changed.coats[0].frequency = 123.5f;
    changed.coats[0].tip_color = {0.25f, 0.5f, 0.75f};
    changed.scene.model = Model::teapot;
    for (const FieldInfo& f : fields()) {
        Look q;
        std::string text = format_value(f, changed);
        ASSERT_TRUE(apply_value(q, f, text).ok) << f.key << "=" << text;
        EXPECT_EQ(format_value(f, q), text) << f.key;
    }
}
