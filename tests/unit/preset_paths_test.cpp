// preset_paths_test.cpp: the model path in presets and on the command line: a path
// is a value of `model` like sphere and teapot, read relative to the preset's folder,
// written relative to it when the file lies inside it and as it is otherwise.
#include "params/param_parse.hpp"
#include "presets/preset.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

TEST(ModelPath, SetTakesBuiltInsOrAPathAndFormatsItBack) {
    FurParams p;
    ASSERT_TRUE(apply_assignment(p, "model=meshes/fox.glb").ok);
    EXPECT_EQ(p.model, static_cast<int>(Model::file));
    EXPECT_EQ(p.model_path, "meshes/fox.glb");
    EXPECT_EQ(format_value(*find_field("model"), p), "meshes/fox.glb");
    EXPECT_FALSE(exactly_equal(p, default_params()));
    FurParams q = p;
    q.model_path = "other.obj";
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
    EXPECT_EQ(load.preset.params.model_path, (dir / "look" / "meshes" / "fox.obj").string());
    // An absolute path stays as it is; a base's path the preset does not set too.
    FurParams base;
    ASSERT_TRUE(apply_assignment(base, "model=keep.obj").ok);
    std::ofstream(dir / "look" / "other.json") << R"({"format": "furlab-preset", "version": 1, "params": {"shells": 5}})";
    EXPECT_EQ(load_preset_file((dir / "look" / "other.json").string(), base).preset.params.model_path, "keep.obj");

    std::string error;
    ASSERT_TRUE(save_preset_file(preset.string(), load.preset, error)) << error;
    EXPECT_NE(test::read_all(preset).find(R"("model": "meshes/fox.obj")"), std::string::npos) << test::read_all(preset);
    // Outside the preset's folder: written as it is (here absolute).
    Preset elsewhere = load.preset;
    elsewhere.params.model_path = (dir / "fox.obj").string();
    ASSERT_TRUE(save_preset_file(preset.string(), elsewhere, error)) << error;
    EXPECT_NE(test::read_all(preset).find("\"model\": \"" + (dir / "fox.obj").string() + "\""), std::string::npos);
    EXPECT_EQ(load_preset_file(preset.string()).preset.params.model_path, (dir / "fox.obj").string());
}

TEST(MapPaths, SetTakesAnyPathAndEmptyIsNone) {
    FurParams p;
    ASSERT_TRUE(apply_assignment(p, "density_map=maps/spots.png").ok);
    EXPECT_EQ(p.density_map, "maps/spots.png");
    EXPECT_EQ(format_value(*find_field("density_map"), p), "maps/spots.png");
    EXPECT_NE(file_path_of(*find_field("density_map"), p), nullptr);
    EXPECT_FALSE(exactly_equal(p, default_params()));
    ASSERT_TRUE(apply_assignment(p, "density_map=").ok);
    EXPECT_EQ(p.density_map, "");
    EXPECT_EQ(file_path_of(*find_field("density_map"), p), nullptr);
    EXPECT_TRUE(exactly_equal(p, default_params()));
    EXPECT_STREQ(field_type_name(find_field("color_map")->type), "path");
    // Only a set map compiles the maps variant.
    EXPECT_NE(variant_defines(p).find("#define FURLAB_MAPS 0"), std::string::npos);
    p.length_map = "short.png";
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
    EXPECT_EQ(load.preset.params.density_map, (dir / "look" / "maps" / "spots.png").string());
    EXPECT_EQ(load.preset.params.length_map, "");
    EXPECT_EQ(load.preset.params.color_map, "/abs/fox.jpg");

    std::string error;
    ASSERT_TRUE(save_preset_file(preset.string(), load.preset, error)) << error;
    const std::string text = test::read_all(preset);
    EXPECT_NE(text.find(R"("density_map": "maps/spots.png")"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("length_map": "")"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("color_map": "/abs/fox.jpg")"), std::string::npos) << text;
    EXPECT_EQ(load_preset_file(preset.string()).preset.params.density_map, load.preset.params.density_map);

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
    FurParams p;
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
    p.model_path = (dir / "fox.obj").string();  // left over, not in use
    EXPECT_TRUE(outside_preset_paths(p, preset).empty());
}
