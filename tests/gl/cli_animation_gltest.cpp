// cli_animation_gltest.cpp: a skinned model from the command line, as an artist uses
// it: `furlab model` lists its joints and clips, `render --animation` plays a clip by
// name into a WebP, a clip it lacks is refused with the names it has, and a file with
// a bad skin is one line and exit 1.
#include "tests/cli_runner.hpp"
#include "tests/skinned_gltf.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace furlab;
namespace fs = std::filesystem;

TEST(CliAnimation, ModelListsRenderPlaysAndBadSkinsAreRefused) {
    const fs::path dir = test::fresh_dir("cli-animation");
    const std::string model = (dir / "cylinder.gltf").string();
    test::write_bytes(model, test::bending_cylinder_gltf());
    test::CliRun r = test::run_cli({"model", model});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("joints: 2 (root, tip)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("0: \"bend\", 2.00 s"), std::string::npos) << r.out;

    const std::string webp = (dir / "bend.webp").string();
    r = test::run_cli({"render", "--model", model, "--animation", "bend", "--frames", "60", "--fps", "30", "--size", "64x48",
                       "--set", "shells=6", "--out", webp});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(test::read_all(webp).substr(0, 4), "RIFF");
    EXPECT_NE(r.out.find("60 frames"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("frame 60/60"), std::string::npos) << "progress, a line a frame: " << r.err;

    r = test::run_cli({"render", "--model", model, "--animation", "walk", "--out", (dir / "x.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("--animation walk: the model's clips are 0 \"bend\""), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));

    const std::string bad = (dir / "zero.gltf").string();
    test::write_bytes(bad, test::bending_cylinder_gltf({.zero_weights = true}));
    r = test::run_cli({"render", "--model", bad, "--out", (dir / "x.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find(bad + ": vertex 0 of mesh"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("weights summing to 0"), std::string::npos) << r.err;
    fs::remove_all(dir);
}
