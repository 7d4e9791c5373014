// preset_hostile_test.cpp: presets made to hurt (issue #18): duplicate keys, numbers
// beyond a float or beyond long long, thousands of warnings, and parameters that JSON
// cannot carry on save. Each gets a message naming its JSON path, in linear time. And
// what the fuzzer found: minus zero, which two saves wrote differently.
#include "presets/preset.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

std::string preset(const std::string& body) { return "{\"format\": \"furlab-preset\", \"version\": 1" + body + "}"; }

bool has(const std::vector<std::string>& lines, const std::string& line) {
    return std::find(lines.begin(), lines.end(), line) != lines.end();
}

}  // namespace

TEST(PresetHostile, DuplicateKeysWarnWithTheirPathAndTheLastWins) {
    PresetLoad r = parse_preset(preset(", \"params\": {\"shells\": 10, \"length\": 0.2, \"shells\": 12}"
                                       ", \"shader_params\": {\"u_a\": [1, 2, 3], \"u_a\": 4, \"u/b\": 1, \"u/b\": 2}"
                                       ", \"name\": \"x\", \"name\": \"y\""));
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    EXPECT_EQ(r.preset.params.view.shells, 12);
    EXPECT_EQ(r.preset.name, "y");
    EXPECT_EQ(r.preset.params.shader_params.at("u_a").numbers, std::vector<float>{4.0f});
    EXPECT_TRUE(has(r.warnings, "/params/shells: duplicate key; the last value is used"));
    EXPECT_TRUE(has(r.warnings, "/shader_params/u_a: duplicate key; the last value is used"));
    EXPECT_TRUE(has(r.warnings, "/shader_params/u~1b: duplicate key; the last value is used"));
    EXPECT_TRUE(has(r.warnings, "/name: duplicate key; the last value is used"));
    EXPECT_EQ(r.warnings.size(), 4u);

    // Inside arrays too, by index.
    r = parse_preset(preset(", \"extra\": [0, {\"a\": 1, \"a\": 2}]"));
    EXPECT_TRUE(has(r.warnings, "/extra/1/a: duplicate key; the last value is used"));
}

TEST(PresetHostile, HugeVersionIsReportedAsWritten) {
    PresetLoad r = parse_preset("{\"format\": \"furlab-preset\", \"version\": 18446744073709551615}");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], "/version: 18446744073709551615 is newer than this furlab reads (up to 4); update furlab");
    r = parse_preset("{\"format\": \"furlab-preset\", \"version\": 9223372036854775807}");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], "/version: 9223372036854775807 is newer than this furlab reads (up to 4); update furlab");
    r = parse_preset("{\"format\": \"furlab-preset\", \"version\": -9223372036854775808}");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], "/version: expected 1 or later, got -9223372036854775808");
}

TEST(PresetHostile, ValuesAFloatCannotHoldAreErrorsNamingThePath) {
    PresetLoad r = parse_preset(preset(", \"shader_params\": {\"u_gain\": 3.5e38}"));
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], "/shader_params/u_gain: 3.5e+38 is beyond the range of a float (+-3.4e38)");
    r = parse_preset(preset(", \"shader_params\": {\"u_tint\": [0, -1e39, 1]}"));
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], "/shader_params/u_tint/1: -1e+39 is beyond the range of a float (+-3.4e38)");
    // The largest float itself is fine, and saves ("3.4028235e+38", a little above
    // it as a double) and loads back.
    r = parse_preset(preset(", \"shader_params\": {\"u_gain\": 3.4028234663852886e38}"));
    ASSERT_TRUE(r.ok);
    PresetLoad again = parse_preset(preset_to_json(r.preset));
    ASSERT_TRUE(again.ok);
    EXPECT_EQ(again.preset.params.shader_params, r.preset.params.shader_params);
    r = parse_preset(preset(", \"shader_params\": {\"u_gain\": 3.4028236e38}"));  // rounds to inf
    EXPECT_FALSE(r.ok);
    // A number beyond a double is refused by the JSON parser.
    r = parse_preset(preset(", \"shader_params\": {\"u_gain\": 1e400}"));
    EXPECT_FALSE(r.ok);
}

TEST(PresetHostile, NonFiniteValuesAreNeverWritten) {
    const fs::path dir = test::fresh_dir("preset-nonfinite");
    Preset p;
    p.params.shader_params["u_gain"] = ShaderParamValue{{std::numeric_limits<float>::infinity()}, false};
    // The text stays JSON (null, as nlohmann writes it) ...
    std::string text = preset_to_json(p);
    EXPECT_TRUE(nlohmann::json::accept(text)) << text;
    EXPECT_NE(text.find("\"u_gain\": null"), std::string::npos) << text;
    // ... and saving refuses, naming the value, leaving no file.
    std::string err;
    EXPECT_FALSE(save_preset_file((dir / "x.json").string(), p, err));
    EXPECT_NE(err.find("/shader_params/u_gain is not a finite number"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "x.json"));

    Preset q;
    q.params.coats[0].length = std::nanf("");
    EXPECT_FALSE(save_preset_file((dir / "y.json").string(), q, err));
    EXPECT_NE(err.find("/coats/0/length is not a finite number"), std::string::npos) << err;
    q.params.coats[0].length = 0.2f;
    q.params.scene.light_dir.y = -std::numeric_limits<float>::infinity();
    EXPECT_FALSE(save_preset_file((dir / "y.json").string(), q, err));
    EXPECT_NE(err.find("/scene/light_dir is not a finite number"), std::string::npos) << err;

    // Invalid UTF-8 in a name cannot make the writer throw either.
    Preset n;
    n.name = "bad \xff name";
    EXPECT_NO_THROW(text = preset_to_json(n));
    EXPECT_TRUE(parse_preset(text).ok);
}

TEST(PresetHostile, WarningsAreCappedAtTwentyAndCounted) {
    std::string body = ", \"params\": {";
    for (int i = 0; i < 5000; ++i) body += (i ? ",\"k" : "\"k") + std::to_string(i) + "\": 1";
    body += "}";
    for (int i = 0; i < 30; ++i) body += ", \"top" + std::to_string(i) + "\": 0";
    PresetLoad r = parse_preset(preset(body));
    ASSERT_TRUE(r.ok);
    ASSERT_EQ(r.warnings.size(), 21u);
    EXPECT_EQ(r.warnings[0], "/top0: unknown key; ignored");
    EXPECT_EQ(r.warnings[19], "/top19: unknown key; ignored");
    EXPECT_EQ(r.warnings[20], "and 5010 more warnings");
}

// Found by the preset fuzzer: minus zero. Saved as "-0", it came back as the integer
// 0, and the second save differed from the first. It is written as 0 now.
TEST(PresetHostile, MinusZeroSavesAsZeroAndTwoSavesAgree) {
    PresetLoad r = parse_preset(preset(R"(, "params": {"secondary_shift": -0.0, "primary_shift": -0})"));
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors.front());
    const std::string saved = preset_to_json(r.preset);
    EXPECT_FALSE(std::regex_search(saved, std::regex("-0([^.0-9]|$)"))) << saved;  // "-0", not "-0.3"
    PresetLoad again = parse_preset(saved);
    ASSERT_TRUE(again.ok);
    EXPECT_EQ(preset_to_json(again.preset), saved);
}
