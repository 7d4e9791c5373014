// preset_test.cpp: the preset format: every warning and error class with its exact
// message, partial presets, a failed load that changes nothing, round trips (same
// values, same bytes), an interrupted save that leaves the old file intact, the
// migration mechanism and the schema kept in step with the field table. (The
// JSONTestSuite, which is not ours to ship, is fed to `preset check` by
// scripts/json-test-suite from .ci/run.)
#include "presets/preset.hpp"
#include "renderer/shader_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

std::string doc(const std::string& params, const std::string& extra = "") {
    return "{\"format\": \"furlab-preset\", \"version\": 1" + extra + ", \"params\": {" + params + "}}";
}

std::string only_error(const PresetLoad& r) {
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors.size(), 1u);
    return r.errors.empty() ? "" : r.errors[0];
}

fs::path temp(const std::string& name) {
    return fs::temp_directory_path() / ("furlab-preset-" + std::to_string(::getpid()) + "-" + name);
}

}  // namespace

TEST(Preset, PartialPresetKeepsDefaults) {
    PresetLoad r = parse_preset(doc("\"wind_strength\": 0.9"));
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_FLOAT_EQ(r.preset.params.motion.wind_strength, 0.9f);
    EXPECT_EQ(r.preset.params.view.shells, default_params().view.shells);
}

TEST(Preset, UnknownKeySuggestsNearest) {
    PresetLoad r = parse_preset(doc("\"shell\": 12"));
    ASSERT_TRUE(r.ok);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], "/params/shell: unknown parameter (did you mean \"shells\"?); ignored");
}

TEST(Preset, OutOfRangeIsClampedWithWarning) {
    PresetLoad r = parse_preset(doc("\"shells\": 300, \"root_color\": [1.5, 0, 0]"));
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.preset.params.view.shells, 256);
    EXPECT_FLOAT_EQ(r.preset.params.coats[0].root_color.r, 1.0f);
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_EQ(r.warnings[0], "/params/shells: 300 is outside 1..256; clamped to 256");
    EXPECT_EQ(r.warnings[1], "/params/root_color: 1.5 is outside 0..1; clamped to 1");
}

TEST(Preset, WrongTypesAreErrorsNamingThePath) {
    EXPECT_EQ(only_error(parse_preset(doc("\"shells\": \"thirty\""))),
              "/params/shells: expected an integer, got the string \"thirty\"");
    EXPECT_EQ(only_error(parse_preset(doc("\"shells\": 3.5"))), "/params/shells: expected an integer, got the number 3.5");
    EXPECT_EQ(only_error(parse_preset(doc("\"length\": true"))), "/params/length: expected a number, got true");
    EXPECT_EQ(only_error(parse_preset(doc("\"antialias\": 1"))),
              "/params/antialias: expected true or false, got the number 1");
    EXPECT_EQ(only_error(parse_preset(doc("\"model\": \"\""))),
              "/params/model: expected one of sphere|teapot or the path of a mesh file, got the string \"\"");
    EXPECT_EQ(only_error(parse_preset(doc("\"tip_color\": [1, 0]"))),
              "/params/tip_color: expected a colour [r, g, b] of 3 numbers, got 2");
    EXPECT_EQ(only_error(parse_preset(doc("\"tip_color\": [1, \"x\", 0]"))),
              "/params/tip_color/1: expected a number, got the string \"x\"");
    EXPECT_EQ(only_error(parse_preset(doc("\"light_dir\": 5"))),
              "/params/light_dir: expected a vector [x, y, z], got the number 5");
    EXPECT_EQ(only_error(parse_preset(doc("\"light_dir\": [0, 0, 0]"))),
              "/params/light_dir: expected a direction, got the zero vector");
}

TEST(Preset, DocumentErrors) {
    EXPECT_EQ(only_error(parse_preset("[1, 2]")), "/: expected a preset object, got an array");
    EXPECT_EQ(only_error(parse_preset("{\"version\": 1}")), "/format: missing; expected \"furlab-preset\"");
    EXPECT_EQ(only_error(parse_preset("{\"format\": \"gimp\", \"version\": 1}")),
              "/format: expected \"furlab-preset\", got the string \"gimp\"");
    EXPECT_EQ(only_error(parse_preset("{\"format\": \"furlab-preset\"}")), "/version: missing; expected an integer");
    EXPECT_EQ(only_error(parse_preset("{\"format\": \"furlab-preset\", \"version\": 5}")),
              "/version: 5 is newer than this furlab reads (up to 4); update furlab");
    EXPECT_EQ(only_error(parse_preset("{\"format\": \"furlab-preset\", \"version\": 0}")),
              "/version: expected 1 or later, got 0");
    EXPECT_EQ(only_error(parse_preset("{\"format\": \"furlab-preset\", \"version\": 1, \"params\": []}")),
              "/params: expected an object, got an array");
    EXPECT_EQ(only_error(parse_preset("{\"format\": \"furlab-preset\", \"version\": 1, \"name\": 3}")),
              "/name: expected a string, got the number 3");
}

TEST(Preset, InvalidJsonHasLineAndColumn) {
    std::string e = only_error(parse_preset("{\n  \"format\": \"furlab-preset\",\n  \"version\": 1,,\n}"));
    EXPECT_EQ(e.rfind("line 3, column 16: invalid JSON: ", 0), 0u) << e;
}

TEST(Preset, EmptyHugeBinaryAndOtherEncodingsAreErrors) {
    EXPECT_EQ(only_error(parse_preset("")), "empty file; expected a furlab preset (JSON)");
    EXPECT_EQ(only_error(parse_preset(std::string(kPresetMaxBytes + 10, ' '))),
              "file is 1048586 bytes; presets are at most 1 MiB");
    EXPECT_EQ(only_error(parse_preset(std::string("{\"a\"\0\1\2}", 8))), "binary data (NUL bytes); expected JSON text");
    EXPECT_EQ(only_error(parse_preset("\xFF\xFE{\0\"\0")), "the file is UTF-16; save it as UTF-8");
    // Invalid UTF-8 inside a string is invalid JSON.
    EXPECT_NE(only_error(parse_preset(doc("", ", \"name\": \"\xC3\x28\""))).find("invalid JSON"), std::string::npos);
    // A UTF-8 byte order mark is fine.
    EXPECT_TRUE(parse_preset("\xEF\xBB\xBF" + doc("")).ok);
}

TEST(Preset, FailedLoadChangesNothing) {
    Look current;
    current.view.shells = 77;
    current.coats[0].tip_color = {0.1f, 0.2f, 0.3f};
    PresetLoad r = parse_preset(doc("\"tip_color\": [0.9, 0.9, 0.9], \"shells\": \"many\""), current);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.preset.params.view.shells, 77);
    EXPECT_EQ(r.preset.params.coats[0].tip_color, current.coats[0].tip_color);
}

TEST(Preset, RoundTripKeepsValuesAndBytes) {
    Preset p;
    p.name = "Round \"trip\"";
    p.description = "äöå, tabs\tand newlines\n";
    p.params.view.shells = 47;
    p.params.coats[0].frequency = 333.3f;
    p.params.coats[0].tip_color = {0.123f, 0.456f, 0.789f};
    p.params.scene.model = Model::teapot;
    p.params.view.antialias = true;
    std::string first = preset_to_json(p);
    PresetLoad r = parse_preset(first);
    ASSERT_TRUE(r.ok) << r.errors[0];
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_EQ(r.preset.name, p.name);
    EXPECT_EQ(r.preset.description, p.description);
    for (const FieldInfo& f : fields()) EXPECT_EQ(format_value(f, r.preset.params), format_value(f, p.params)) << f.key;
    EXPECT_EQ(preset_to_json(r.preset), first);
    // One key per line, in table order: a changed parameter is a one-line diff.
    Preset q = r.preset;
    q.params.motion.gravity = 0.75f;
    std::string second = preset_to_json(q);
    int differing = 0;
    std::istringstream a(first), b(second);
    for (std::string la, lb; std::getline(a, la) && std::getline(b, lb);) differing += la != lb;
    EXPECT_EQ(differing, 1);
}

TEST(Preset, InterruptedSaveLeavesOldFileIntact) {
    fs::path path = temp("keep.json");
    Preset old;
    old.name = "Old";
    std::string err;
    ASSERT_TRUE(save_preset_file(path.string(), old, err)) << err;
    const std::string before = preset_to_json(old);
    Preset fresh;
    fresh.name = "New";
    fresh.params.view.shells = 99;
    for (size_t cut : {size_t{0}, size_t{1}, size_t{100}, before.size() - 1}) {
        EXPECT_FALSE(save_preset_file(path.string(), fresh, err, cut));
        EXPECT_NE(err.find("write failed"), std::string::npos) << err;
        std::ifstream in(path);
        std::string now((std::istreambuf_iterator<char>(in)), {});
        EXPECT_EQ(now, before) << "cut at " << cut;
    }
    // No temporary left behind.
    for (const auto& e : fs::directory_iterator(path.parent_path()))
        EXPECT_EQ(e.path().filename().string().find(path.filename().string() + ".tmp"), std::string::npos);
    // An unwritable folder: a clear message, nothing written.
    EXPECT_FALSE(save_preset_file("/nonexistent-dir/x.json", fresh, err));
    EXPECT_NE(err.find("/nonexistent-dir/x.json"), std::string::npos);
    fs::remove(path);
}

TEST(Preset, FileErrorsArePrefixedWithThePath) {
    PresetLoad r = load_preset_file("/no/such/preset.json");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors[0], "/no/such/preset.json: cannot open (No such file or directory)");
    fs::path path = temp("bad.json");
    std::ofstream(path) << doc("\"shells\": \"thirty\"");
    r = load_preset_file(path.string());
    EXPECT_EQ(r.errors[0], path.string() + ": /params/shells: expected an integer, got the string \"thirty\"");
    fs::remove(path);
}

TEST(Preset, SchemaFileIsInStepWithTheFieldTable) {
    std::string err;
    auto file = read_text_file(std::string(FURLAB_TEST_SOURCE_DIR) + "/presets/preset.schema.json", err);
    ASSERT_TRUE(file) << err;
    EXPECT_EQ(*file, preset_schema_json()) << "regenerate: build/furlab preset schema > presets/preset.schema.json";
}

TEST(Preset, OlderVersionsAreMigrated) {
    // A pretend version 2 that renamed "length" to "fur_length": a v1 file is migrated
    // on load, a v2 file is read as it is, a v3 file is refused.
    PresetMigration v1_to_v2 = [](nlohmann_json_document& doc) {
        auto& params = doc["params"];
        if (params.contains("length")) {
            params["fur_length_v2"] = params["length"];
            params.erase("length");
        }
        doc["version"] = 2;
    };
    const std::string v1 = R"({"format": "furlab-preset", "version": 1, "params": {"length": 0.3}})";
    PresetLoad r = parse_preset_versioned(v1, default_params(), 2, {v1_to_v2});
    ASSERT_TRUE(r.ok);
    // The migrated key is unknown to this build's table: the migration really ran.
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].rfind("/params/fur_length_v2: unknown parameter", 0), 0u) << r.warnings[0];
    EXPECT_FALSE(parse_preset_versioned(R"({"format": "furlab-preset", "version": 3})", default_params(), 2,
                                        {v1_to_v2}).ok);
    // This build: version 1 is current and loads without any migration.
    EXPECT_TRUE(parse_preset(v1).ok);
    EXPECT_FLOAT_EQ(parse_preset(v1).preset.params.coats[0].length, 0.3f);
}

TEST(Preset, ShaderParamsRoundTripAndAreKeptWhateverTheShaderDeclares) {
    // Values of uniforms no shader declares any more load and save unchanged too:
    // the preset knows nothing of the shaders, so nothing is lost.
    PresetLoad r = parse_preset(doc("\"shells\": 12", ", \"shader_params\": {\"u_curl\": 0.5, \"u_sparkle\": true, "
                                                      "\"u_tint\": [1, 0.8, 0.6], \"u_gone\": 2}"));
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
    const ShaderParamValues& sp = r.preset.params.shader_params;
    ASSERT_EQ(sp.size(), 4u);
    EXPECT_EQ(sp.at("u_curl").numbers, std::vector<float>{0.5f});
    EXPECT_TRUE(sp.at("u_sparkle").boolean);
    EXPECT_EQ(sp.at("u_tint").numbers, (std::vector<float>{1.0f, 0.8f, 0.6f}));
    std::string text = preset_to_json(r.preset);
    EXPECT_NE(text.find("\"shader_params\": {\n    \"u_curl\": 0.5,\n    \"u_gone\": 2,\n    \"u_sparkle\": true,\n"
                        "    \"u_tint\": [1, 0.8, 0.6]\n  }"),
              std::string::npos)
        << text;
    PresetLoad again = parse_preset(text);
    ASSERT_TRUE(again.ok);
    EXPECT_EQ(again.preset.params.shader_params, sp);
    EXPECT_EQ(preset_to_json(again.preset), text) << "same bytes";
}

TEST(Preset, BadShaderParamValuesNameTheirPath) {
    EXPECT_EQ(only_error(parse_preset(doc("", ", \"shader_params\": {\"u_tint\": [1, 2]}"))),
              "/shader_params/u_tint: expected a number, true or false, or three numbers r,g,b, got an array");
    EXPECT_EQ(only_error(parse_preset(doc("", ", \"shader_params\": 3"))),
              "/shader_params: expected an object, got the number 3");
}
