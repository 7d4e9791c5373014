// maps_gltest.cpp: the density, length and colour maps end to end. The map images
// are written by the test itself (write_png): a white map draws exactly what no map
// draws, a black density or length map leaves bare skin, a grey length map halves
// the coat's reach, a colour map tints, a missing map is exit 1 naming the file (and
// the preset it came from), a preset finds its map beside it, a map saved again
// while the renderer runs shows at the next frame, and a model's own colour texture
// (OBJ map_Kd; glTF baseColorTexture, a file beside it or image bytes inside it)
// stands in for an empty color_map, a texture that cannot be read named in a warning.
#include "assets/image_io.hpp"
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_test_files.hpp"
#include "tests/gltf_files.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

fs::path dir() { return test::once_dir("maps-gl"); }

struct Rgb {
    uint8_t r, g, b;
};

// A w x h PNG of one colour, or (stripes > 0) of vertical stripes of `rgb` and black.
fs::path write_map(const std::string& name, Rgb rgb, int stripes = 0, int w = 64, int h = 32) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(static_cast<size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool on = stripes == 0 || (x * stripes * 2 / w) % 2 == 0;
            uint8_t* px = img.at(x, y);
            px[0] = on ? rgb.r : 0;
            px[1] = on ? rgb.g : 0;
            px[2] = on ? rgb.b : 0;
            px[3] = 255;
        }
    const fs::path file = dir() / name;
    std::string err;
    EXPECT_TRUE(write_png(file.string(), img, err)) << err;
    return file;
}

Image render(const std::vector<std::string>& extra) { return test::render_png(dir() / "out.png", "160x120", extra); }

bool same(const Image& a, const Image& b) { return a.width == b.width && a.height == b.height && a.rgba == b.rgba; }

// Largest channel difference over the image.
int max_difference(const Image& a, const Image& b) {
    int m = 0;
    for (size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i) m = std::max(m, std::abs(a.rgba[i] - b.rgba[i]));
    return m;
}

// Pixels that differ from the top-left (background) one.
int covered(const Image& img) {
    int n = 0;
    const uint8_t* bg = img.at(0, 0);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = img.at(x, y);
            n += std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 6 ? 1 : 0;
        }
    return n;
}

// Mean green over red of the covered pixels: how far the coat is tinted towards red.
double green_over_red(const Image& img) {
    double g = 0, r = 0;
    const uint8_t* bg = img.at(0, 0);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = img.at(x, y);
            if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) <= 6) continue;
            r += p[0];
            g += p[1];
        }
    return r > 0 ? g / r : 1.0;
}

const std::vector<std::string> kPlain = {"--set", "blur=none", "--set", "antialias=false"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

}  // namespace

TEST(Maps, WhiteIsNoMapAndBlackDensityOrLengthIsBareSkin) {
    const fs::path white = write_map("white.png", {255, 255, 255});
    const fs::path black = write_map("black.png", {0, 0, 0});
    for (const char* model : {"sphere", "teapot"}) {
        const Image none = render({"--model", model});
        for (const char* key : {"density_map", "length_map", "color_map"})
            EXPECT_TRUE(same(none, render({"--model", model, "--set", std::string(key) + "=" + white.string()})))
                << key << " white on the " << model << " must equal no map, pixel for pixel";
        const Image no_density = render({"--model", model, "--set", "density_map=" + black.string()});
        const Image no_length = render({"--model", model, "--set", "length_map=" + black.string()});
        EXPECT_FALSE(same(none, no_density));
        // Both leave the base surface only: the same picture (up to the anti-aliasing
        // taps' approximate sine, a level or so).
        EXPECT_LE(max_difference(no_density, no_length), 2) << model;
        EXPECT_LT(covered(no_density), covered(none)) << "bare skin covers less than the coat";
    }
}

TEST(Maps, GreyLengthMapHalvesTheCoatsReach) {
    const Image full = render(kPlain);
    const Image bare = render(with(kPlain, {"--set", "length_map=" + write_map("black-l.png", {0, 0, 0}).string()}));
    const Image half = render(with(kPlain, {"--set", "length_map=" + write_map("grey.png", {128, 128, 128}).string()}));
    const double coat = covered(full) - covered(bare), half_coat = covered(half) - covered(bare);
    ASSERT_GT(coat, 100);
    // The coat's ring outside the base: a ring of half the width covers about half.
    EXPECT_GT(half_coat / coat, 0.3) << half_coat << " of " << coat;
    EXPECT_LT(half_coat / coat, 0.7) << half_coat << " of " << coat;
}

TEST(Maps, ColorMapTints) {
    const double plain = green_over_red(render({}));
    const double red = green_over_red(render({"--set", "color_map=" + write_map("red.png", {255, 40, 40}).string()}));
    EXPECT_LT(red, 0.6 * plain) << red << " vs " << plain;
}

TEST(Maps, MissingOrBrokenMapExitsOneNamingTheFile) {
    const fs::path missing = dir() / "nowhere.png";
    test::CliRun r = test::run_cli({"render", "--size", "32x24", "--out", (dir() / "x.png").string(), "--set",
                                    "density_map=" + missing.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find(missing.string() + ": "), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir() / "x.png"));
    const fs::path junk = dir() / "junk.png";
    test::write_bytes(junk, "not an image at all");
    r = test::run_cli({"render", "--size", "32x24", "--out", (dir() / "x.png").string(), "--set",
                       "color_map=" + junk.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find(junk.string() + ": not a PNG or JPEG image"), std::string::npos) << r.err;
}

TEST(Maps, PresetFindsItsMapBesideItAndNamesItWhenMoved) {
    const fs::path look = dir() / "look";
    fs::create_directories(look);
    fs::copy_file(write_map("stripes.png", {255, 255, 255}, 4), look / "stripes.png",
                  fs::copy_options::overwrite_existing);
    const fs::path preset = look / "striped.json";
    std::ofstream(preset) << R"({"format": "furlab-preset", "version": 1, "params": {"density_map": "stripes.png"}})";
    const Image striped = render({"--preset", preset.string()});
    EXPECT_FALSE(same(striped, render({})));
    EXPECT_EQ(test::run_cli({"preset", "check", preset.string()}).rc, 0);

    fs::rename(look / "stripes.png", dir() / "moved.png");
    test::CliRun r = test::run_cli({"render", "--size", "32x24", "--out", (dir() / "y.png").string(), "--preset",
                                    preset.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find((look / "stripes.png").string() + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(the density_map of preset " + preset.string() + ")"), std::string::npos) << r.err;
    test::CliRun check = test::run_cli({"preset", "check", preset.string()});
    EXPECT_EQ(check.rc, 1);
    EXPECT_NE(check.out.find("/params/density_map: " + (look / "stripes.png").string() + ": no such file"),
              std::string::npos) << check.out;
    // The rest of the preset applies when --set replaces the map.
    EXPECT_EQ(test::run_cli({"render", "--size", "32x24", "--out", (dir() / "y.png").string(), "--preset",
                             preset.string(), "--set", "density_map=" + (dir() / "moved.png").string()}).rc, 0);
}

TEST(Maps, AMapSavedAgainShowsAtTheNextFrame) {
    Renderer& r = test::renderer();
    const fs::path map = dir() / "live.png";
    fs::copy_file(write_map("live-red.png", {255, 30, 30}), map, fs::copy_options::overwrite_existing);
    Look p;
    p.coats[0].color_map = map.string();
    auto draw = [&] {
        RenderTarget t;
        std::string err;
        EXPECT_TRUE(t.create(80, 60, err)) << err;
        test::assets().prepare(p);  // as the editor does before a frame
        r.draw(p, r.default_camera(p, 80.0f / 60), 0.0, t);
        return t.read_pixels();
    };
    const double before = green_over_red(draw());
    EXPECT_FALSE(test::assets().maps_changed(p));
    // The paint program saves a green version (its time set past the first's, as a
    // later save has, whatever the file system's clock resolution).
    const auto first = fs::last_write_time(map);
    fs::copy_file(write_map("live-green.png", {30, 255, 30}), map, fs::copy_options::overwrite_existing);
    fs::last_write_time(map, first + std::chrono::seconds(1));
    EXPECT_TRUE(test::assets().maps_changed(p));
    const double after = green_over_red(draw());
    EXPECT_FALSE(test::assets().maps_changed(p));
    EXPECT_GT(after, 2.0 * before) << before << " -> " << after;
    EXPECT_TRUE(r.notes().empty());
    // Removed: drawn without it, and said.
    fs::remove(map);
    EXPECT_TRUE(test::assets().maps_changed(p));
    draw();
    ASSERT_FALSE(r.notes().empty());
    EXPECT_NE(r.notes()[0].find(map.string()), std::string::npos) << r.notes()[0];
}

TEST(Maps, ModelsOwnColourTextureStandsInForAnEmptyColorMap) {
    const fs::path folder = dir() / "textured";
    fs::create_directories(folder);
    test::write_bytes(folder / "torus.obj", "mtllib torus.mtl\nusemtl fur\n" + test::torus_obj(64, 32, true));
    test::write_bytes(folder / "torus.mtl", "newmtl fur\nKd 1 1 1\nmap_Kd tex/red.png\n");
    fs::create_directories(folder / "tex");
    fs::copy_file(write_map("mat-red.png", {255, 30, 30}), folder / "tex" / "red.png",
                  fs::copy_options::overwrite_existing);
    const std::string model = (folder / "torus.obj").string();
    const double textured = green_over_red(render({"--model", model}));
    const double own_map = green_over_red(render({"--model", model, "--set", "color_map=" +
                                                  write_map("white-c.png", {255, 255, 255}).string()}));
    EXPECT_LT(textured, 0.6 * own_map) << textured << " vs " << own_map;
    Look p;
    p.scene.model = Model::file;
    p.scene.model_path = model;
    EXPECT_EQ(test::assets().prepare(p), "");
    EXPECT_EQ(test::assets().model_color_texture(p), (folder / "tex" / "red.png").string());
}

// The glTF material's baseColorTexture, as a PNG beside the model and as PNG bytes in
// its buffer (assimp's embedded "*0"), in a .gltf and in a .glb: a red texture draws
// red fur, a green one green; an explicit color_map wins over either.
TEST(Maps, GltfBaseColorTextureStandsInForAnEmptyColorMap) {
    const fs::path folder = dir() / "gltf";
    fs::create_directories(folder);
    const fs::path red = write_map("gltf-red.png", {255, 30, 30}), green = write_map("gltf-green.png", {30, 255, 30});
    fs::copy_file(red, folder / "red.png", fs::copy_options::overwrite_existing);
    fs::copy_file(green, folder / "green.png", fs::copy_options::overwrite_existing);
    const std::string red_bytes = test::read_all(red), green_bytes = test::read_all(green);
    const std::string white = write_map("gltf-white.png", {255, 255, 255}).string();
    struct Case {
        const char* file;
        test::GltfTexture tex;
        test::GltfContainer container;
        bool red;
        const char* texture_key;  // what model_color_texture names, beside the model
    };
    using C = test::GltfContainer;
    const Case cases[] = {{"external-red.gltf", {"red.png", ""}, C::gltf, true, "red.png"},
                          {"embedded-green.gltf", {"", green_bytes}, C::gltf, false, "embedded-green.gltf#*0"},
                          {"embedded-red.glb", {"", red_bytes}, C::glb, true, "embedded-red.glb#*0"},
                          {"external-green.glb", {"green.png", ""}, C::glb, false, "green.png"}};
    Image explicit_white;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        const std::string model = (folder / c.file).string();
        test::write_bytes(model, test::textured_torus_gltf(c.tex, c.container));
        Look p;
        p.scene.model = Model::file;
        p.scene.model_path = model;
        EXPECT_EQ(test::assets().prepare(p), "");
        EXPECT_EQ(test::assets().model_color_texture(p), (folder / c.texture_key).string());
        const double textured = green_over_red(render({"--model", model}));
        const Image own = render({"--model", model, "--set", "color_map=" + white});
        const double own_map = green_over_red(own);
        if (c.red) EXPECT_LT(textured, 0.6 * own_map) << textured << " vs " << own_map;
        else EXPECT_GT(textured, 1.5 * own_map) << textured << " vs " << own_map;
        // The same torus with the same explicit map draws the same, whatever its texture.
        if (explicit_white.rgba.empty()) explicit_white = own;
        else EXPECT_TRUE(same(own, explicit_white)) << "an explicit color_map must win over the model's texture";
    }
}

// A texture the model names that is not there, or image bytes inside it that do not
// decode: the render goes on without it and the warning names what failed.
TEST(Maps, AGltfTextureThatCannotBeReadIsNamedInAWarning) {
    const fs::path folder = dir() / "gltf-bad";
    fs::create_directories(folder);
    const fs::path missing = folder / "missing.gltf", corrupt = folder / "corrupt.glb";
    test::write_bytes(missing, test::textured_torus_gltf({"tex/gone.png", ""}, test::GltfContainer::gltf));
    test::write_bytes(corrupt, test::textured_torus_gltf({"", "no image in here"}, test::GltfContainer::glb));
    for (const auto& [model, named] : {std::pair{missing, (folder / "tex" / "gone.png").string()},
                                       std::pair{corrupt, corrupt.string() + "#*0"}}) {
        const fs::path out = dir() / "bad-out.png";
        test::CliRun r = test::run_cli({"render", "--size", "80x60", "--out", out.string(), "--model", model.string()});
        EXPECT_EQ(r.rc, 0) << r.err;
        EXPECT_NE(r.err.find("warning: " + named + ": "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("drawing without the color_map"), std::string::npos) << r.err;
    }
}
