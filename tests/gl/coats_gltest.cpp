// coats_gltest.cpp: looks of several coats drawn through the real pipeline: the
// library's looks draw exactly the same from their version 2 text (the migration), a
// coat that is hidden draws nothing (the stacked path equals the one-coat path), both
// coats of each two-coat library look show, guard hairs stand over the undercoat
// which shows between them (shells and march), and `render --coats N --set coats.N.key=...` makes the
// same frame as the preset it describes.
#include "params/coats.hpp"
#include "presets/preset.hpp"
#include "assets/image_io.hpp"
#include "renderer/shader_files.hpp"
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_images.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

using namespace furlab;
namespace fs = std::filesystem;

namespace {
const fs::path kLibrary = fs::path(FURLAB_TEST_SOURCE_DIR) / "presets" / "library";
constexpr int kW = 240, kH = 180;

Image draw(const Look& p) { return test::render_image(p, test::default_camera(p, kW, kH), kW, kH); }

// Whether the two frames are the same, byte for byte.
bool identical(const Image& a, const Image& b) { return a.width == b.width && a.height == b.height && a.rgba == b.rgba; }
}  // namespace

TEST(Coats, EveryLibraryLookDrawsTheSameFromItsSavedText) {
    int count = 0, version_1 = 0, current = 0;
    for (const auto& e : fs::directory_iterator(kLibrary)) {
        if (e.path().extension() != ".json") continue;
        PresetLoad file = load_preset_file(e.path().string());
        ASSERT_TRUE(file.ok) << e.path();
        version_1 += file.version == 1;
        current += file.version == kPresetVersion;
        PresetLoad again = parse_preset(preset_to_json(file.preset));
        ASSERT_TRUE(again.ok) << e.path();
        EXPECT_EQ(again.version, kPresetVersion);
        EXPECT_TRUE(identical(draw(file.preset.params), draw(again.preset.params))) << e.path();
        ++count;
    }
    EXPECT_GE(count, 19);
    EXPECT_GE(version_1, 2);  // the seed looks stay version 1 files: the old reader meets real files
    EXPECT_GE(current, 20);   // the others were retuned into the current lighting
}

TEST(Coats, AHiddenCoatDrawsNothing) {
    // The stacked path (two coats, one hidden) against the one-coat path, for both
    // patterns and both methods, with fins.
    for (Method method : {Method::shells, Method::march})
        for (const char* pattern : {"seed", "strands"}) {
            Look one;
            one.view.method = method;
            one.coats[0].pattern = std::string(pattern) == "seed" ? Pattern::seed : Pattern::strands;
            Look two = one;
            Coat hidden = coat_template(two, 0, CoatTemplate::guard_hairs);
            hidden.visible = false;
            ASSERT_TRUE(insert_coat(two, 1, hidden));
            EXPECT_TRUE(identical(draw(one), draw(two))) << pattern << (method == Method::march ? ", march" : "");
        }
}

TEST(Coats, BothCoatsOfEachTwoCoatLibraryLookShow) {
    for (const char* name : {"husky", "red-fox-winter", "otter", "tabby-guard-hairs"}) {
        PresetLoad load = load_preset_file((kLibrary / (std::string(name) + ".json")).string());
        ASSERT_TRUE(load.ok) << name;
        const Look& look = load.preset.params;
        ASSERT_EQ(coat_count(look), 2) << name;
        Look guard_alone = look, under_alone = look;
        guard_alone.coats[0].visible = false;
        under_alone.coats[1].visible = false;
        const Image both = draw(look);
        const double without_under = test::mean_abs_diff(both, draw(guard_alone));
        const double without_guard = test::mean_abs_diff(both, draw(under_alone));
        EXPECT_GT(without_under, 1.0) << name << ": the undercoat does not show";
        EXPECT_GT(without_guard, 1.0) << name << ": the guard hairs do not show";
        std::cout << name << ": mean difference without the undercoat " << without_under
                  << ", without the guard hairs " << without_guard << "\n";
    }
}

namespace {
// GuardHairsStandOverTheUndercoat..., drawn with `method`.
void expect_guard_hairs_over_undercoat(Method method) {
    SCOPED_TRACE(method == Method::march ? "method=march" : "method=shells");
    // A green undercoat and sparse red guard hairs three times as long, unlit colours.
    Look look;
    look.view.method = method;
    look.view.blur = Blur::none;
    look.view.silhouette = Silhouette::none;
    look.coats[0].ambient = 1.0f;
    look.coats[0].diffuse = look.coats[0].specular = look.coats[0].inner_shadow = 0.0f;
    look.motion.wind_strength = look.motion.gravity = 0.0f;
    look.coats[0].length = 0.05f;
    look.coats[0].root_color = look.coats[0].tip_color = glm::vec3(0.0f, 1.0f, 0.0f);
    Coat guard = look.coats[0];
    guard.length = 0.15f;
    guard.pattern = Pattern::strands;
    guard.density = 0.3f;
    guard.root_color = guard.tip_color = glm::vec3(1.0f, 0.0f, 0.0f);
    ASSERT_TRUE(insert_coat(look, 1, guard));
    look.scene.background = glm::vec3(0.0f);
    const Image img = draw(look);
    // Green shows through (the undercoat between the guard hairs), red covers part of it.
    size_t green = 0, red = 0, pixels = 0;
    for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
        const int r = img.rgba[i], g = img.rgba[i + 1];
        if (r + g < 40) continue;  // background
        ++pixels;
        green += g > 2 * r;
        red += r > 2 * g;
    }
    ASSERT_GT(pixels, 1000u);
    EXPECT_GT(green, pixels / 10) << "the undercoat does not show between the guard hairs";
    EXPECT_GT(red, pixels / 10) << "the guard hairs do not cover the undercoat";
    // Above the undercoat's tips only guard hairs: along the top of the contour (the
    // fringe the undercoat cannot reach), no pixel is green.
    const Camera cam = test::default_camera(look, kW, kH);
    Look bare = look;
    bare.coats[0].visible = false;
    bare.coats[1].visible = false;
    const Image skin = test::render_image(bare, cam, kW, kH);
    int top = -1;  // the first row of the skin from the top, in the middle column
    for (int y = kH - 1; y >= 0 && top < 0; --y)
        if (skin.rgba[(static_cast<size_t>(y) * kW + kW / 2) * 4 + 1] + skin.rgba[(static_cast<size_t>(y) * kW + kW / 2) * 4] > 0) top = y;
    ASSERT_GT(top, 0);
    size_t green_above = 0;
    for (int y = top + 6; y < kH; ++y)
        for (int x = kW / 2 - 20; x < kW / 2 + 20; ++x) {
            const size_t i = (static_cast<size_t>(y) * kW + x) * 4;
            green_above += img.rgba[i + 1] > 2 * img.rgba[i] && img.rgba[i + 1] > 20;
        }
    EXPECT_EQ(green_above, 0u) << "undercoat above its own length";
}
}  // namespace

TEST(Coats, GuardHairsStandOverTheUndercoatWhichShowsBetweenThem) { expect_guard_hairs_over_undercoat(Method::shells); }

// The march walks one coat a pass, in height slabs (renderer_coats.cpp): the same
// composition, and near the shells' frame of the same look.
TEST(Coats, MarchedCoatsStandOverEachOtherAsTheShellsDo) {
    expect_guard_hairs_over_undercoat(Method::march);
    PresetLoad load = load_preset_file((kLibrary / "husky.json").string());
    ASSERT_TRUE(load.ok);
    Look shells = load.preset.params, march = shells;
    march.view.method = Method::march;
    const Image marched = draw(march);
    EXPECT_EQ(test::renderer().notes(), std::vector<std::string>{}) << "no note: the coats are marched";
    const double to_shells = test::mean_abs_diff(marched, draw(shells));
    Look guard_alone = march, under_alone = march;
    guard_alone.coats[0].visible = false;
    under_alone.coats[1].visible = false;
    const double without_under = test::mean_abs_diff(marched, draw(guard_alone));
    const double without_guard = test::mean_abs_diff(marched, draw(under_alone));
    std::cout << "husky marched: mean difference to the shells " << to_shells << ", without the undercoat "
              << without_under << ", without the guard hairs " << without_guard << "\n";
    EXPECT_GT(without_under, 1.0) << "the marched undercoat does not show";
    EXPECT_GT(without_guard, 1.0) << "the marched guard hairs do not show";
    EXPECT_LT(to_shells, 0.6 * std::min(without_under, without_guard)) << "the marched coats are not the shells' look";
}

TEST(Coats, TheCommandLineMakesTheSameFrameAsThePresetItDescribes) {
    const fs::path dir = fs::temp_directory_path() / "furlab-coats-cli";
    fs::create_directories(dir);
    const std::string preset = (kLibrary / "red-fox-winter.json").string();
    PresetLoad load = load_preset_file(preset);
    ASSERT_TRUE(load.ok);
    // Each coat's settings as coats.N.key on top of --coats 2.
    std::vector<std::string> args{"render", "--size", "160x120", "--coats", "2"};
    for (int c = 0; c < 2; ++c)
        for (const FieldInfo& f : fields())
            if (f.scope == Scope::coat || c == 0)
                args.insert(args.end(), {"--set", (f.scope == Scope::coat ? "coats." + std::to_string(c) + "." : "") +
                                                      std::string(f.key) + "=" +
                                                      format_value(f, load.preset.params, c)});
    args.insert(args.end(), {"--out", (dir / "cli.png").string()});
    test::CliRun cli = test::run_cli(args);
    ASSERT_EQ(cli.rc, 0) << cli.err;
    test::CliRun from_preset =
        test::run_cli({"render", "--size", "160x120", "--preset", preset, "--out", (dir / "preset.png").string()});
    ASSERT_EQ(from_preset.rc, 0) << from_preset.err;
    std::string e;
    auto a = read_png((dir / "cli.png").string(), e), b = read_png((dir / "preset.png").string(), e);
    ASSERT_TRUE(a && b) << e;
    // format_value rounds (%g); the frames agree within rounding, not bit for bit.
    EXPECT_LT(test::mean_abs_diff(*a, *b), 0.5);
    fs::remove_all(dir);
}

// A shader folder copied before the slabs: its march.frag walks every layer whatever
// the pass, so the coats would be drawn again and again; they are drawn as shells,
// and the note says why.
TEST(Coats, AMarchFragWithoutSlabsDrawsTheCoatsAsShells) {
    const fs::path dir = fs::temp_directory_path() / ("furlab-old-march-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir);
    std::string err;
    std::string text = *read_text_file(dir / "march.frag", err);
    for (const char* from : {"uniform int u_march_top;\n", "uniform int u_march_bottom;\n"}) {
        const size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.erase(at, std::string(from).size());
    }
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"float(u_march_top)", "float(u_shells)"},
                                   {"layer = u_march_top; layer >= u_march_bottom;", "layer = u_shells; layer >= 1;"}}) {
        const size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
    }
    std::ofstream(dir / "march.frag", std::ios::trunc) << text;
    std::vector<ShaderDiagnostic> diags;
    std::unique_ptr<Renderer> old = Renderer::create(dir, diags, test::assets());
    ASSERT_TRUE(old) << (diags.empty() ? "" : diags.front().to_string());
    PresetLoad load = load_preset_file((kLibrary / "husky.json").string());
    ASSERT_TRUE(load.ok);
    Look march = load.preset.params;
    march.view.method = Method::march;
    const Image drawn = test::render_image(march, test::default_camera(march, kW, kH), kW, kH, 0.0, old.get());
    ASSERT_EQ(old->notes().size(), 1u);
    EXPECT_NE(old->notes()[0].find("march.frag reads no u_march_top"), std::string::npos) << old->notes()[0];
    // One coat still marches with it.
    Look one;
    one.view.method = Method::march;
    test::render_image(one, test::default_camera(one, kW, kH), kW, kH, 0.0, old.get());
    EXPECT_TRUE(old->notes().empty()) << old->notes()[0];
    EXPECT_GT(test::mean_abs_diff(drawn, draw(Look{})), 1.0);
    fs::remove_all(dir);
}
