// color_space_test.cpp: the colour arithmetic of the linear lighting space
// (params/color_space.hpp) and the preset upgrade that keeps older looks as they
// looked: a preset from before version 3 says nothing of the lighting space, so it
// loads lit as displayed and without a tone curve; one that says loads as it says.
#include "assets/environment.hpp"
#include "params/color_space.hpp"
#include "presets/preset.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace furlab;

TEST(ColorSpace, SrgbDecodesAndEncodesBack) {
    EXPECT_FLOAT_EQ(srgb_to_linear(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(srgb_to_linear(1.0f), 1.0f);
    EXPECT_NEAR(srgb_to_linear(0.5f), 0.214041f, 1e-6f);  // IEC 61966-2-1
    EXPECT_NEAR(srgb_to_linear(0.04f), 0.04f / 12.92f, 1e-7f);  // the linear segment
    for (int i = 0; i <= 255; ++i) {
        const float v = static_cast<float>(i) / 255.0f;
        EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 1e-5f) << i;
    }
    EXPECT_FLOAT_EQ(srgb_to_linear(2.0f), 1.0f);  // clamped, as GL's sRGB decoding is
}

TEST(ColorSpace, TheFilmicCurveHasAToeAndRollsOffBelowOne) {
    EXPECT_EQ(tonemapped(glm::vec3(0.0f), Tonemap::filmic), glm::vec3(0.0f));
    EXPECT_EQ(tonemapped(glm::vec3(3.0f), Tonemap::none), glm::vec3(1.0f));
    // (The fit rises past 1 at 0.6 x = 7.24, about 3.6 stops over 1: white from there.)
    float last = 0.0f;
    for (float x = 0.01f; x < 12.0f; x *= 1.5f) {
        const float y = tonemapped(glm::vec3(x), Tonemap::filmic).x;
        EXPECT_GT(y, last) << x;  // rising
        EXPECT_LT(y, 1.0f) << x;  // never clipped
        last = y;
    }
    // Mid-grey 0.18 stays near mid-grey; light at 1 is kept off white.
    EXPECT_NEAR(tonemapped(glm::vec3(0.18f), Tonemap::filmic).x, 0.14f, 0.02f);
    EXPECT_LT(tonemapped(glm::vec3(1.0f), Tonemap::filmic).x, 0.7f);
    // The grade: exposure is a power of two on the light.
    EXPECT_EQ(graded(glm::vec3(0.1f), 1.0f, Tonemap::none), linear_to_srgb(glm::vec3(0.2f)));
}

TEST(ColorSpace, ThePanelsColoursAreDecodedOnlyForLinearLight) {
    Look p;
    EXPECT_EQ(p.view.lighting_space, LightingSpace::linear);
    EXPECT_EQ(shading_color(glm::vec3(0.5f), p), srgb_to_linear(glm::vec3(0.5f)));
    p.view.lighting_space = LightingSpace::display;
    EXPECT_EQ(shading_color(glm::vec3(0.5f), p), glm::vec3(0.5f));
}

TEST(ColorSpace, OlderPresetsLoadLitAsDisplayedAndNewOnesAsTheySay) {
    const std::string v1 = R"({"format": "furlab-preset", "version": 1, "params": {"length": 0.3}})";
    const std::string v2 = R"({"format": "furlab-preset", "version": 2, "view": {"shells": 12}})";
    const std::string v2_bare = R"({"format": "furlab-preset", "version": 2})";
    const std::string v2_said = R"({"format": "furlab-preset", "version": 2, "view": {"tonemap": "filmic"}})";
    const std::string v3 = R"({"format": "furlab-preset", "version": 3, "view": {"shells": 12}})";
    for (const std::string& text : {v1, v2, v2_bare}) {
        PresetLoad r = parse_preset(text);
        ASSERT_TRUE(r.ok) << r.errors[0];
        EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
        EXPECT_EQ(r.preset.params.view.lighting_space, LightingSpace::display) << text;
        EXPECT_EQ(r.preset.params.view.tonemap, Tonemap::none) << text;
        EXPECT_EQ(r.preset.params.scene.environment, Environment::none) << text;
    }
    PresetLoad said = parse_preset(v2_said);
    ASSERT_TRUE(said.ok);
    EXPECT_EQ(said.preset.params.view.lighting_space, LightingSpace::display);
    EXPECT_EQ(said.preset.params.view.tonemap, Tonemap::filmic);
    PresetLoad now = parse_preset(v3);
    ASSERT_TRUE(now.ok);
    EXPECT_EQ(now.preset.params.view.lighting_space, LightingSpace::linear);
    EXPECT_EQ(now.preset.params.view.tonemap, Tonemap::filmic);
    EXPECT_EQ(now.preset.params.scene.environment, Environment::none) << "version 3 had no studio by default";
    EXPECT_FALSE(now.preset.params.scene.shadows) << "nor shadows";
    EXPECT_EQ(now.preset.params.scene.self_shadow, 0.0f);
    // Version 4 says nothing: the defaults, the studio and both shadows.
    PresetLoad v4 = parse_preset(R"({"format": "furlab-preset", "version": 4, "view": {"shells": 12}})");
    ASSERT_TRUE(v4.ok);
    EXPECT_EQ(v4.preset.params.scene.environment, default_params().scene.environment);
    EXPECT_EQ(v4.preset.params.scene.shadows, default_params().scene.shadows);
    EXPECT_EQ(v4.preset.params.scene.self_shadow, default_params().scene.self_shadow);
    // A /view that is not an object is the reader's error, not the upgrade's crash.
    PresetLoad bad = parse_preset(R"({"format": "furlab-preset", "version": 2, "view": [1]})");
    ASSERT_FALSE(bad.ok);
    EXPECT_NE(bad.errors[0].find("/view"), std::string::npos) << bad.errors[0];
}

// The environment's diffuse light (assets/environment.hpp): a uniform panorama of 1
// gives 1 for every normal (the constant ambient's), and a sky lit from above gives
// more to a normal facing up than to one facing down.
TEST(EnvironmentLight, TheHarmonicsOfAUniformPanoramaAreOneEverywhere) {
    FloatImage one;
    one.width = 64;
    one.height = 32;
    one.rgb.assign(64 * 32 * 3, 1.0f);
    const auto sh = irradiance_sh(one);
    for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0.6f, -0.8f, 0)})
        EXPECT_NEAR(sh_irradiance(sh, n).x, 1.0f, 0.01f);
    const auto sky = irradiance_sh(generated_environment(Environment::sky));
    EXPECT_GT(sh_irradiance(sky, {0, 1, 0}).z, 2.0f * sh_irradiance(sky, {0, -1, 0}).z);
    // u 0.25 looks left (-x), 0.75 right; v 0 is the zenith.
    EXPECT_LT(panorama_direction(16, 16, 64, 32).x, -0.99f);
    EXPECT_GT(panorama_direction(48, 16, 64, 32).x, 0.99f);
    EXPECT_GT(panorama_direction(0, 0, 64, 32).y, 0.99f);
}

// Hostile .hdr files: each a clear message naming the file, nothing decoded past
// what its header allows; a good one reads back what was written.
TEST(EnvironmentFile, HostileHdrFilesAreRefusedWithTheirNames) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("furlab-hdr-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto write = [&](const std::string& name, const std::string& bytes) {
        std::ofstream(dir / name, std::ios::binary) << bytes;
        return (dir / name).string();
    };
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n";
    struct Case {
        std::string name, bytes, said;
    } cases[] = {
        {"empty.hdr", "", "not a Radiance .hdr image"},
        {"png.hdr", std::string("\x89PNG\r\n\x1a\n", 8), "not a Radiance .hdr image"},
        {"huge.hdr", header + "-Y 100000 +X 100000\n", "furlab reads images of at most"},
        {"no-size.hdr", header + "garbage\n", "not a Radiance .hdr image"},
        {"truncated.hdr", header + "-Y 64 +X 64\n\x02\x02\x00\x40", "not a Radiance .hdr image"},
    };
    for (const Case& c : cases) {
        std::string error;
        const std::string path = write(c.name, c.bytes);
        EXPECT_FALSE(read_hdr(path, error)) << c.name;
        EXPECT_NE(error.find(path), std::string::npos) << error;
        EXPECT_NE(error.find(c.said), std::string::npos) << c.name << ": " << error;
    }
    FloatImage img;
    img.width = 4;
    img.height = 2;
    img.rgb = {0.5f, 1, 2, 4, 8, 16, 0, 0, 0, 1, 1, 1, 0.25f, 0.125f, 0.0625f, 3, 3, 3, 5, 6, 7, 9, 10, 11};
    std::string error;
    ASSERT_TRUE(write_hdr((dir / "good.hdr").string(), img, error)) << error;
    const std::optional<FloatImage> back = read_hdr((dir / "good.hdr").string(), error);
    ASSERT_TRUE(back) << error;
    ASSERT_EQ(back->rgb.size(), img.rgb.size());
    for (size_t i = 0; i < img.rgb.size(); ++i) EXPECT_NEAR(back->rgb[i], img.rgb[i], img.rgb[i] / 64.0f + 1e-3f) << i;
    // An .hdr file named as a map is refused as one.
    EXPECT_FALSE(read_image((dir / "good.hdr").string(), error));
    EXPECT_NE(error.find("maps are PNG or JPEG"), std::string::npos) << error;
    std::filesystem::remove_all(dir);
}
