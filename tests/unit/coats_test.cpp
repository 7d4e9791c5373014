// coats_test.cpp: a look as a stack of coats (params/coats.hpp): setting paths, the
// stack's edits, comparisons over every coat, and version 2 presets with their coats
// (and version 1 files read as one coat).
#include "params/coats.hpp"
#include "params/param_parse.hpp"
#include "presets/preset.hpp"

#include <gtest/gtest.h>

using namespace furlab;

namespace {
Look two_coats() {
    Look look;
    look.coats[0].name = "undercoat";
    look.coats[0].length = 0.06f;
    const Coat guard = coat_template(look, 0, CoatTemplate::guard_hairs);
    EXPECT_TRUE(insert_coat(look, 1, guard));
    return look;
}
}  // namespace

TEST(Coats, EverySettingBelongsToTheSceneACoatTheMotionOrTheView) {
    EXPECT_EQ(find_field("length")->scope, Scope::coat);
    EXPECT_EQ(find_field("density_map")->scope, Scope::coat);
    EXPECT_EQ(find_field("lighting")->scope, Scope::coat);
    EXPECT_EQ(find_field("shells")->scope, Scope::view);
    EXPECT_EQ(find_field("blur")->scope, Scope::view);
    EXPECT_EQ(find_field("model")->scope, Scope::scene);
    EXPECT_EQ(find_field("light_dir")->scope, Scope::scene);
    EXPECT_EQ(find_field("wind_strength")->scope, Scope::motion);
    EXPECT_EQ(find_field("inertia")->scope, Scope::motion);
}

TEST(Coats, ACoatsSettingPathSetsOneCoatAndABareKeyEveryCoat) {
    Look look = two_coats();
    ASSERT_EQ(coat_count(look), 2);
    ASSERT_TRUE(apply_assignment(look, "coats.1.length=0.3").ok);
    EXPECT_FLOAT_EQ(look.coats[0].length, 0.06f);
    EXPECT_FLOAT_EQ(look.coats[1].length, 0.3f);
    ASSERT_TRUE(apply_assignment(look, "density=0.5").ok);
    EXPECT_FLOAT_EQ(look.coats[0].density, 0.5f);
    EXPECT_FLOAT_EQ(look.coats[1].density, 0.5f);
    ASSERT_TRUE(apply_assignment(look, "coats.0.name=wool").ok);
    EXPECT_EQ(look.coats[0].name, "wool");
    ASSERT_TRUE(apply_assignment(look, "coats.1.visible=false").ok);
    EXPECT_FALSE(look.coats[1].visible);
    // A look-level key is the look's; errors say which coat there is and where a key belongs.
    ASSERT_TRUE(apply_assignment(look, "shells=12").ok);
    EXPECT_EQ(look.view.shells, 12);
    EXPECT_EQ(apply_assignment(look, "coats.2.length=0.1").error,
              "coats.2.length: there is no coat 2 (the look has 2 coats, 0..1)");
    EXPECT_EQ(apply_assignment(look, "coats.0.shells=3").error,
              "coats.0.shells: shells is the look's (view), not a coat's; set it as shells=...");
    EXPECT_EQ(apply_assignment(look, "coats.x.length=1").error, "coats.x.length: expected coats.N.key, N a coat's number from 0");
    EXPECT_NE(apply_assignment(look, "coats.1.lenght=1").error.find("did you mean 'length'"), std::string::npos);
    // All or none: a value out of range for every coat changes none.
    const Look before = look;
    EXPECT_FALSE(apply_assignment(look, "length=9").ok);
    EXPECT_TRUE(exactly_equal(look, before));
}

TEST(Coats, TheStackKeepsOneToFourCoatsAndEachItsOwnValues) {
    Look look = two_coats();
    EXPECT_EQ(look.coats[1].name, "guard hairs");
    EXPECT_GT(look.coats[1].length, look.coats[0].length);
    EXPECT_EQ(unused_coat_name(look, "guard hairs"), "guard hairs 2");
    // Moving coat 1 below coat 0 swaps the coats only, not the look's settings.
    look.view.shells = 17;
    ASSERT_TRUE(move_coat(look, 1, 0));
    EXPECT_EQ(look.coats[0].name, "guard hairs");
    EXPECT_EQ(look.coats[1].name, "undercoat");
    EXPECT_FLOAT_EQ(look.coats[1].length, 0.06f);
    EXPECT_EQ(look.view.shells, 17);
    ASSERT_TRUE(insert_coat(look, 2, coat_holder(look, 0)));
    ASSERT_TRUE(insert_coat(look, 0, coat_holder(look, 1)));
    EXPECT_EQ(coat_count(look), 4);
    EXPECT_FALSE(insert_coat(look, 1, coat_holder(look, 1)));  // at most four
    ASSERT_TRUE(remove_coat(look, 0));
    ASSERT_TRUE(remove_coat(look, 2));
    ASSERT_TRUE(remove_coat(look, 1));
    EXPECT_EQ(coat_count(look), 1);
    EXPECT_FALSE(remove_coat(look, 0));  // never none
    EXPECT_EQ(look.coats[0].name, "guard hairs");
    // The settings a coat draws with: the look's, and its own coat fields.
    Look two = two_coats();
    two.view.shells = 40;
    const Look guard = coat_params(two, 1);
    EXPECT_EQ(guard.view.shells, 40);
    EXPECT_EQ(coat_count(guard), 1);
    EXPECT_EQ(guard.coats[0].pattern, Pattern::strands);
    EXPECT_FLOAT_EQ(fur_reach(two), guard.coats[0].length);
    two.coats[1].visible = false;
    EXPECT_FLOAT_EQ(fur_reach(two), 0.06f);
}

TEST(Coats, ComparisonsSeeEveryCoat) {
    const Look a = two_coats();
    Look b = a;
    EXPECT_TRUE(exactly_equal(a, b));
    b.coats[1].tip_color.x += 0.1f;
    EXPECT_FALSE(exactly_equal(a, b));
    EXPECT_FALSE(equal_as_saved(a, b));
    EXPECT_FALSE(same_look(a, b));
    b = a;
    b.coats[1].visible = false;
    EXPECT_FALSE(equal_as_saved(a, b));
    b = a;
    b.coats.resize(1);
    EXPECT_FALSE(same_look(a, b));
}

TEST(Coats, AVersion4PresetHoldsTheCoatsAndReadsBackTheSame) {
    Preset preset;
    preset.name = "two";
    preset.params = two_coats();
    preset.params.coats[1].visible = false;
    const std::string text = preset_to_json(preset);
    EXPECT_NE(text.find("\"version\": 4"), std::string::npos);
    EXPECT_NE(text.find("\"coats\": [\n    {\n      \"name\": \"undercoat\",\n      \"visible\": true,\n      \"length\": 0.06,"),
              std::string::npos) << text;
    EXPECT_NE(text.find("\"view\": {\n    \"shells\": 30,"), std::string::npos) << text;
    EXPECT_EQ(text.find("\"params\""), std::string::npos);
    PresetLoad r = parse_preset(text);
    ASSERT_TRUE(r.ok) << r.errors[0];
    EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
    EXPECT_EQ(r.version, 4);
    EXPECT_TRUE(exactly_equal(r.preset.params, preset.params));
    EXPECT_EQ(preset_to_json(r.preset), text);
}

TEST(Coats, PresetMessagesNameTheCoatsPaths) {
    auto load = [](const std::string& body) {
        return parse_preset("{\"format\": \"furlab-preset\", \"version\": 2, " + body + "}");
    };
    PresetLoad r = load(R"("coats": [{"length": 0.1}, {"length": 0.9, "shells": 4, "lenght": 1}])");
    ASSERT_TRUE(r.ok);
    ASSERT_EQ(r.warnings.size(), 3u);
    EXPECT_EQ(r.warnings[0], "/coats/1/length: 0.9 is outside 0..0.5; clamped to 0.5");
    EXPECT_EQ(r.warnings[1], "/coats/1/shells: a setting of the view, not of the coat (it belongs in /view/shells); ignored");
    EXPECT_EQ(r.warnings[2], "/coats/1/lenght: unknown parameter (did you mean \"length\"?); ignored");
    EXPECT_EQ(coat_count(r.preset.params), 2);
    EXPECT_EQ(r.preset.params.coats[1].name, "coat 2");  // unnamed: by its place
    r = load(R"("view": {"length": 0.2})");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], "/view/length: a setting of the coat, not of the view (it belongs in /coats/N); ignored");
    EXPECT_EQ(load(R"("coats": [])").errors, std::vector<std::string>{"/coats: expected 1 to 4 coats, got 0"});
    EXPECT_EQ(load(R"("coats": [{}, {}, {}, {}, {}])").errors, std::vector<std::string>{"/coats: expected 1 to 4 coats, got 5"});
    EXPECT_EQ(load(R"("coats": {"length": 1})").errors,
              std::vector<std::string>{"/coats: expected a list of coats, got an object"});
    EXPECT_EQ(load(R"("coats": [{"length": "long"}])").errors,
              std::vector<std::string>{"/coats/0/length: expected a number, got the string \"long\""});
    EXPECT_EQ(load(R"("coats": [{"visible": 1}])").errors,
              std::vector<std::string>{"/coats/0/visible: expected true or false, got the number 1"});
    EXPECT_EQ(load(R"("scene": [1])").errors, std::vector<std::string>{"/scene: expected an object, got an array"});
    // Version 2 has no /params, and version 1 nothing else.
    EXPECT_EQ(load(R"("params": {})").warnings, std::vector<std::string>{"/params: unknown key; ignored"});
}

TEST(Coats, AVersion1PresetIsOneCoatWhateverTheBaseHeld) {
    const std::string v1 = R"({"format": "furlab-preset", "version": 1, "params": {"length": 0.3, "shells": 9}})";
    PresetLoad r = parse_preset(v1, two_coats());
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.version, 1);
    EXPECT_EQ(coat_count(r.preset.params), 1);
    EXPECT_FLOAT_EQ(r.preset.params.coats[0].length, 0.3f);
    EXPECT_EQ(r.preset.params.view.shells, 9);
}
