// preset_paths_test.cpp: the model path in presets and on the command line: a path
// is a value of `model` like sphere and teapot, read relative to the preset's folder,
// written relative to it when the file lies inside it and as it is otherwise; and a
// path a preset sets outside its folder (absolute, or ../) read with a warning that
// `preset check --strict` fails on.
#include "params/param_parse.hpp"
#include "presets/preset.hpp"
#include "assets/image_io.hpp"
#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

TEST(ModelPath, SetTakesBuiltInsOrAPathAndFormatsItBack) {
    Look p;
    ASSERT_TRUE(apply_assignment(p, "model=meshes/fox.glb").ok);
    EXPECT_EQ(p.scene.model, Model::file);
    EXPECT_EQ(p.scene.model_path, "meshes/fox.glb");
    EXPECT_EQ(format_value(*find_field("model"), p), "meshes/fox.glb");
    EXPECT_FALSE(exactly_equal(p, default_params()));
    Look q = p;
    q.scene.model_path = "other.obj";
    EXPECT_FALSE(equal_as_saved(p, q));
    ASSERT_TRUE(apply_assignment(p, "model=teapot").ok);
    EXPECT_EQ(format_value(*find_field("model"), p), "teapot");
    EXPECT_FALSE(apply_assignment(p, "model=").ok);
    EXPECT_NE(expected_text(*find_field("model")).find("or the path of a mesh file"), std::string::npos);
    // Other enums still take only their options.
    EXPECT_FALSE(apply_assignment(p, "blur=some/file").ok);
}

TEST(ModelPath, PresetReadsRelativeToItsFolderAndWritesRelativeWhenInside) {
    const fs::path dir = test::fresh_dir("preset-paths");
    fs::create_directories(dir / "look" / "meshes");
    const fs::path preset = dir / "look" / "fox.json";
    std::ofstream(preset) << R"({"format": "furlab-preset", "version": 1, "params": {"model": "meshes/fox.obj"}})";
    PresetLoad load = load_preset_file(preset.string());
    ASSERT_TRUE(load.ok);
    EXPECT_EQ(load.preset.params.scene.model_path, (dir / "look" / "meshes" / "fox.obj").string());
    // An absolute path stays as it is; a base's path the preset does not set too.
    Look base;
    ASSERT_TRUE(apply_assignment(base, "model=keep.obj").ok);
    std::ofstream(dir / "look" / "other.json") << R"({"format": "furlab-preset", "version": 1, "params": {"shells": 5}})";
    EXPECT_EQ(load_preset_file((dir / "look" / "other.json").string(), base).preset.params.scene.model_path, "keep.obj");

    std::string error;
    ASSERT_TRUE(save_preset_file(preset.string(), load.preset, error)) << error;
    EXPECT_NE(test::read_all(preset).find(R"("model": "meshes/fox.obj")"), std::string::npos) << test::read_all(preset);
    // Outside the preset's folder: written as it is (here absolute).
    Preset elsewhere = load.preset;
    elsewhere.params.scene.model_path = (dir / "fox.obj").string();
    ASSERT_TRUE(save_preset_file(preset.string(), elsewhere, error)) << error;
    EXPECT_NE(test::read_all(preset).find("\"model\": \"" + (dir / "fox.obj").string() + "\""), std::string::npos);
    EXPECT_EQ(load_preset_file(preset.string()).preset.params.scene.model_path, (dir / "fox.obj").string());
}

TEST(MapPaths, SetTakesAnyPathAndEmptyIsNone) {
    Look p;
    ASSERT_TRUE(apply_assignment(p, "density_map=maps/spots.png").ok);
    EXPECT_EQ(p.coats[0].density_map, "maps/spots.png");
    EXPECT_EQ(format_value(*find_field("density_map"), p), "maps/spots.png");
    EXPECT_NE(file_path_of(*find_field("density_map"), p), nullptr);
    EXPECT_FALSE(exactly_equal(p, default_params()));
    ASSERT_TRUE(apply_assignment(p, "density_map=").ok);
    EXPECT_EQ(p.coats[0].density_map, "");
    EXPECT_EQ(file_path_of(*find_field("density_map"), p), nullptr);
    EXPECT_TRUE(exactly_equal(p, default_params()));
    EXPECT_STREQ(field_type_name(find_field("color_map")->type), "path");
    // Only a set map compiles the maps variant.
    EXPECT_NE(variant_defines(p).find("#define FURLAB_MAPS 0"), std::string::npos);
    p.coats[0].length_map = "short.png";
    EXPECT_NE(variant_defines(p).find("#define FURLAB_MAPS 1"), std::string::npos);
    EXPECT_NE(variant_key(p), variant_key(default_params()));
}

TEST(MapPaths, PresetReadsRelativeToItsFolderAndWritesRelativeWhenInside) {
    const fs::path dir = test::fresh_dir("preset-map-paths");
    fs::create_directories(dir / "look" / "maps");
    const fs::path preset = dir / "look" / "fox.json";
    std::ofstream(preset) << R"({"format": "furlab-preset", "version": 1, "params": {"density_map": "maps/spots.png",
        "length_map": "", "color_map": "/abs/fox.jpg"}})";
    PresetLoad load = load_preset_file(preset.string());
    ASSERT_TRUE(load.ok) << (load.errors.empty() ? "" : load.errors[0]);
    EXPECT_EQ(load.preset.params.coats[0].density_map, (dir / "look" / "maps" / "spots.png").string());
    EXPECT_EQ(load.preset.params.coats[0].length_map, "");
    EXPECT_EQ(load.preset.params.coats[0].color_map, "/abs/fox.jpg");

    std::string error;
    ASSERT_TRUE(save_preset_file(preset.string(), load.preset, error)) << error;
    const std::string text = test::read_all(preset);
    EXPECT_NE(text.find(R"("density_map": "maps/spots.png")"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("length_map": "")"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("color_map": "/abs/fox.jpg")"), std::string::npos) << text;
    EXPECT_EQ(load_preset_file(preset.string()).preset.params.coats[0].density_map, load.preset.params.coats[0].density_map);

    // Not a string: an error naming the key.
    PresetLoad bad = parse_preset(R"({"format": "furlab-preset", "version": 1, "params": {"color_map": 3}})");
    EXPECT_FALSE(bad.ok);
    ASSERT_FALSE(bad.errors.empty());
    EXPECT_NE(bad.errors[0].find("/params/color_map: expected the path of an image file"), std::string::npos)
        << bad.errors[0];
}

// What the editor says on save: the paths that stay absolute because they lie outside
// the preset's folder, by field, and none for paths inside it or fields not in use.
TEST(ModelPath, OutsidePathsAreNamedByFieldAndInsideOnesAreNot) {
    const fs::path dir = test::fresh_dir("preset-outside");
    const fs::path preset = dir / "look" / "fox.json";
    Look p;
    EXPECT_TRUE(outside_preset_paths(p, preset).empty());
    ASSERT_TRUE(apply_assignment(p, "model=" + (dir / "fox.obj").string()).ok);
    ASSERT_TRUE(apply_assignment(p, "density_map=" + (dir / "look" / "maps" / "d.png").string()).ok);
    ASSERT_TRUE(apply_assignment(p, "length_map=" + (dir / "other" / "l.png").string()).ok);
    const std::vector<OutsidePath> out = outside_preset_paths(p, preset);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].key, "model");
    EXPECT_EQ(out[0].path, (dir / "fox.obj").string());
    EXPECT_EQ(out[1].key, "length_map");
    // Inside the folder (a step down is fine), and a built-in model: nothing to say.
    ASSERT_TRUE(apply_assignment(p, "model=" + (dir / "look" / "m" / "fox.obj").string()).ok);
    ASSERT_TRUE(apply_assignment(p, "length_map=").ok);
    EXPECT_TRUE(outside_preset_paths(p, preset).empty());
    ASSERT_TRUE(apply_assignment(p, "model=teapot").ok);
    p.scene.model_path = (dir / "fox.obj").string();  // left over, not in use
    EXPECT_TRUE(outside_preset_paths(p, preset).empty());
}

// Issue #23: a path a preset sets that is absolute or leads out of its folder is read
// all the same, but every load warns, naming the key and the path, past the cap on
// warnings; a path inside the folder (a step down, or up and back in) does not.
TEST(PresetPaths, PathsLeavingTheFolderAreReadWithAWarning) {
    const fs::path dir = test::fresh_dir("preset-leaving");
    fs::create_directories(dir / "look");
    const fs::path preset = dir / "look" / "cat.json";
    std::ofstream(preset) << R"({"format": "furlab-preset", "version": 1, "params": {
        "model": "meshes/../cat.obj", "density_map": "../x/y.png", "length_map": "maps/l.png",
        "color_map": "/abs/c.png"}})";
    PresetLoad load = load_preset_file(preset.string());
    ASSERT_TRUE(load.ok) << (load.errors.empty() ? "" : load.errors[0]);
    ASSERT_EQ(load.warnings.size(), 2u) << ::testing::PrintToString(load.warnings);
    const std::string why = " lies outside the preset's folder (read anyway; absolute or ../ paths in a shared "
                            "preset can read your files)";
    EXPECT_EQ(load.warnings[0], preset.string() + ": /params/density_map: \"../x/y.png\"" + why);
    EXPECT_EQ(load.warnings[1], preset.string() + ": /params/color_map: \"/abs/c.png\"" + why);
    ASSERT_EQ(load.outside.size(), 2u);
    EXPECT_EQ(load.outside[0].key, "density_map");
    EXPECT_EQ(load.outside[0].path, "../x/y.png");
    EXPECT_EQ(load.outside[1].key, "color_map");
    // Read anyway: resolved as before.
    EXPECT_EQ(load.preset.params.coats[0].density_map, (dir / "x" / "y.png").string());
    EXPECT_EQ(load.preset.params.coats[0].color_map, "/abs/c.png");

    // Only paths inside: no warning at all.
    std::ofstream(preset, std::ios::trunc) << R"({"format": "furlab-preset", "version": 1, "params": {
        "model": "cat.obj", "density_map": "maps/./d.png", "length_map": "maps/../l.png"}})";
    load = load_preset_file(preset.string());
    ASSERT_TRUE(load.ok);
    EXPECT_TRUE(load.warnings.empty()) << load.warnings[0];
    EXPECT_TRUE(load.outside.empty());
}

TEST(PresetPaths, LeavingPathsAreWarnedPastTheCapAndForPastedPresets) {
    // Twenty unknown keys fill the warnings; the path's is there all the same.
    std::string text = R"({"format": "furlab-preset", "version": 1, "params": {)";
    for (int i = 0; i < 25; ++i) text += "\"junk" + std::to_string(i) + "\": 1, ";
    text += R"("model": "maps/../../../home/me/.ssh/id.obj"}})";
    PresetLoad pasted = parse_preset(text);  // as from the clipboard: no file, no folder
    ASSERT_TRUE(pasted.ok);
    ASSERT_EQ(pasted.outside.size(), 1u);
    EXPECT_EQ(pasted.outside[0].key, "model");
    bool named = false;
    for (const std::string& w : pasted.warnings)
        named |= w.rfind("/params/model: \"maps/../../../home/me/.ssh/id.obj\" lies outside", 0) == 0;
    EXPECT_TRUE(named);
    EXPECT_EQ(pasted.warnings.back(), "and 5 more warnings");

    // A path kept from the base (the look on screen) is not the preset's: no warning.
    Look base;
    ASSERT_TRUE(apply_assignment(base, "color_map=/already/open.png").ok);
    PresetLoad kept = parse_preset(R"({"format": "furlab-preset", "version": 1, "params": {"shells": 9}})", base);
    ASSERT_TRUE(kept.ok);
    EXPECT_TRUE(kept.warnings.empty()) << kept.warnings[0];
    // A failed load warns about nothing it will not read.
    PresetLoad failed = parse_preset(R"({"format": "furlab-preset", "version": 1, "params": {
        "model": "/abs/m.obj", "shells": "x"}})");
    EXPECT_FALSE(failed.ok);
    EXPECT_TRUE(failed.outside.empty());
}

// The editor's status line (said before the files are read), escaped for printing.
TEST(PresetPaths, TheNoteNamesEveryFileOnOneLine) {
    const std::vector<OutsidePath> paths = {{"model", "../m/cat.glb", "/scene/model"}, {"color_map", "/c\x1b[2J.png", "/coats/0/color_map"}};
    EXPECT_EQ(leaving_paths_note("cat.json", paths),
              "cat.json reads files outside its folder: model \"../m/cat.glb\", color_map \"/c\\x1b[2J.png\"");
    EXPECT_EQ(leaving_path_warning(paths[1]).rfind("/coats/0/color_map: \"/c\\x1b[2J.png\" lies outside", 0), 0u);
}

// `furlab preset check`: the warning printed, "(warning)" and exit 0 without --strict,
// exit 1 with it; a preset whose files are all inside its folder passes both.
TEST(PresetPaths, CheckStrictFailsOnPathsLeavingTheFolder) {
    const fs::path dir = test::fresh_dir("preset-leaving-check");
    fs::create_directories(dir / "look" / "maps");
    fs::create_directories(dir / "x");
    // check reads the maps (header first), so they are real images.
    Image white;
    white.width = white.height = 2;
    white.rgba.assign(16, 255);
    std::string e;
    ASSERT_TRUE(write_png((dir / "x" / "y.png").string(), white, e)) << e;
    ASSERT_TRUE(write_png((dir / "look" / "maps" / "d.png").string(), white, e)) << e;
    const fs::path out = dir / "look" / "out.json", in = dir / "look" / "in.json";
    std::ofstream(out) << R"({"format": "furlab-preset", "version": 1, "params": {"density_map": "../x/y.png"}})";
    std::ofstream(in) << R"({"format": "furlab-preset", "version": 1, "params": {"density_map": "maps/d.png"}})";
    const std::string warning =
        out.string() + ": /params/density_map: \"../x/y.png\" lies outside the preset's folder (read anyway; ";
    test::CliRun r = test::run_cli({"preset", "check", out.string()});
    EXPECT_EQ(r.rc, 0) << r.out;
    EXPECT_NE(r.out.find(warning), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("can read your files) (warning)\n"), std::string::npos) << r.out;
    r = test::run_cli({"preset", "check", "--strict", out.string()});
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_NE(r.out.find(warning), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("(warning)"), std::string::npos) << r.out;
    r = test::run_cli({"preset", "check", "--strict", in.string()});
    EXPECT_EQ(r.rc, 0) << r.out;
    EXPECT_EQ(r.out, in.string() + ": ok\n");
    fs::remove_all(dir);
}
