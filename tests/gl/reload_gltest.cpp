// reload_gltest.cpp: shaders edited while furlab runs. A reload swaps the programs
// (the render changes); a broken edit keeps the last good programs drawing and
// reports the right file and line; fixing it reloads again.
#include "renderer/renderer.hpp"
#include "renderer/shader_files.hpp"
#include "tests/gl/gl_environment.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <unistd.h>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

const uint8_t* centre(const Image& img) { return img.at(img.width / 2, img.height / 2); }

Image draw(Renderer& r, const Look& p) {
    RenderTarget t;
    std::string err;
    EXPECT_TRUE(t.create(64, 48, err)) << err;
    r.draw(p, r.default_camera(p, 64.0f / 48), 0.0, t);
    return t.read_pixels();
}

void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
    std::string err;
    std::string text = *read_text_file(file, err);
    size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(file, std::ios::trunc) << text;
}

// A copy of the shipped shaders in a temporary folder (removed at the end of the
// test), to edit, and a renderer reading it.
struct ShaderCopy {
    explicit ShaderCopy(const std::string& name)
        : dir(fs::temp_directory_path() / ("furlab-" + name + "-" + std::to_string(::getpid()))) {
        fs::remove_all(dir);
        fs::copy(FURLAB_TEST_SHADER_DIR, dir);
        std::vector<ShaderDiagnostic> diags;
        renderer = Renderer::create(dir, diags, test::assets());
    }
    ~ShaderCopy() { fs::remove_all(dir); }
    fs::path dir;
    std::unique_ptr<Renderer> renderer;
};

}  // namespace

TEST(ShaderReload, SwapsProgramsKeepsTheLastGoodOneAndReportsErrors) {
    ShaderCopy copy("reload");
    const fs::path& dir = copy.dir;
    Renderer* r = copy.renderer.get();
    ASSERT_NE(r, nullptr);
    std::vector<ShaderDiagnostic> diags;
    Look p;
    p.view.silhouette = Silhouette::none;
    p.view.tonemap = Tonemap::none;  // the filmic curve would roll magenta's 1 off to 214
    Image before = draw(*r, p);

    // An edit that compiles: every fragment magenta.
    replace_in(dir / "shell.frag", "    frag_color = vec4(color, alpha);", "    frag_color = vec4(1.0, 0.0, 1.0, 1.0);");
    diags.clear();
    ASSERT_TRUE(r->reload_shaders(p, diags)) << (diags.empty() ? "" : diags[0].to_string());
    Image magenta = draw(*r, p);
    EXPECT_NE(before.rgba, magenta.rgba);
    EXPECT_EQ(centre(magenta)[0], 255);
    EXPECT_EQ(centre(magenta)[1], 0);

    // A broken edit in an included file: reported there, and the old program stays.
    replace_in(dir / "lighting.glsl", "    vec3 base_color = u_tint * mix(u_root_color, u_tip_color, h);",
               "    vec3 base_color = u_tint * mix(u_root_color, u_tip_color, h) oops;");
    diags.clear();
    EXPECT_FALSE(r->reload_shaders(p, diags));
    bool found = false;
    for (const ShaderDiagnostic& d : diags)
        found |= d.file == (dir / "lighting.glsl").string() && d.line > 0 && d.severity == "error";
    EXPECT_TRUE(found) << (diags.empty() ? "no diagnostics" : diags[0].to_string());
    EXPECT_EQ(draw(*r, p).rgba, magenta.rgba);

    // Fixed: reloads again.
    replace_in(dir / "lighting.glsl", " oops;", ";");
    diags.clear();
    EXPECT_TRUE(r->reload_shaders(p, diags));
}

TEST(ShaderReload, ProgramsWhoseFilesDidNotChangeAreKept) {
    ShaderCopy copy("reload-keep");
    Renderer* r = copy.renderer.get();
    ASSERT_NE(r, nullptr);
    std::vector<ShaderDiagnostic> diags;
    Look p = test::seed_lit();  // the shells' variant, without the opacity program
    draw(*r, p);
    ASSERT_TRUE(r->reload_shaders(p, diags));
    EXPECT_EQ(r->programs_kept_by_last_reload(), 6) << "nothing changed: nothing rebuilt";
    // shell.frag is the shells' alone.
    replace_in(copy.dir / "shell.frag", "    frag_color = vec4(color, alpha);", "    frag_color = vec4(color, alpha * 0.5);");
    ASSERT_TRUE(r->reload_shaders(p, diags));
    EXPECT_EQ(r->programs_kept_by_last_reload(), 5) << "the fins, the polygon, the two blurs and the ground are kept";
    Image half = draw(*r, p);
    // lighting.glsl is included by the shells, the fins and the background polygon (the
    // ground reads shadow.glsl alone).
    replace_in(copy.dir / "lighting.glsl", "    vec3 base_color = u_tint * mix(u_root_color, u_tip_color, h);",
               "    vec3 base_color = u_tint * mix(u_root_color, u_tip_color, h) * 0.5;");
    ASSERT_TRUE(r->reload_shaders(p, diags));
    EXPECT_EQ(r->programs_kept_by_last_reload(), 3) << "only the two blurs and the ground are kept";
    EXPECT_NE(draw(*r, p).rgba, half.rgba) << "the rebuilt programs draw";
}

TEST(ShaderReload, FromAnotherFolderSwitchesOnlyIfItBuilds) {
    // The editor's start on a last good copy: the renderer reads the copy, then moves
    // to the artist's folder once that builds; a folder that does not build leaves it
    // on the copy, and variants built later still come from the copy.
    ShaderCopy good("reload-from-good"), other("reload-from-other");
    Renderer* r = good.renderer.get();
    ASSERT_NE(r, nullptr);
    Look p;
    p.view.silhouette = Silhouette::none;
    std::vector<ShaderDiagnostic> diags;
    replace_in(other.dir / "shell.frag", "    frag_color = vec4(color, alpha);", "    frag_color = vec4(color, alpha) oops;");
    EXPECT_FALSE(r->reload_shaders(p, diags, other.dir));
    EXPECT_EQ(r->shader_dir(), good.dir);
    Look other_variant = p;
    other_variant.view.antialias = !p.view.antialias;
    draw(*r, other_variant);
    EXPECT_TRUE(r->notes().empty()) << "a new variant still builds, from the good folder: " << r->notes()[0];
    replace_in(other.dir / "shell.frag", "    frag_color = vec4(color, alpha) oops;", "    frag_color = vec4(1.0, 0.0, 1.0, 1.0);");
    diags.clear();
    ASSERT_TRUE(r->reload_shaders(p, diags, other.dir)) << (diags.empty() ? "" : diags[0].to_string());
    EXPECT_EQ(r->shader_dir(), other.dir);
    EXPECT_EQ(centre(draw(*r, p))[1], 0) << "drawn with the other folder's magenta shells";
}

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// Live GL program and shader objects: names are small integers in Mesa, so asking
// about each name up to well past the largest handed out counts them all.
std::pair<int, int> live_program_and_shader_objects() {
    int programs = 0, shaders = 0;
    for (GLuint id = 1; id < 20000; ++id) {
        programs += glIsProgram(id) == GL_TRUE;
        shaders += glIsShader(id) == GL_TRUE;
    }
    return {programs, shaders};
}

long resident_kib() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

}  // namespace

TEST(ShaderReload, ThousandEditReloadCyclesLeaveObjectsAndMemoryFlat) {
    // Under the sanitizers a cycle costs ten times as much: fewer cycles there
    // (FURLAB_RELOAD_CYCLES), the same checks.
    const char* env = std::getenv("FURLAB_RELOAD_CYCLES");
    const int cycles = env ? std::atoi(env) : 1000;
    ShaderCopy copy("reload-cycles");
    const fs::path& dir = copy.dir;
    Renderer* r = copy.renderer.get();
    ASSERT_NE(r, nullptr);
    std::vector<ShaderDiagnostic> diags;
    Look p;
    const std::string line = "    frag_color = vec4(color, alpha);";
    std::string err;
    const std::string original = *read_text_file(dir / "shell.frag", err);
    auto edit = [&](int i) {
        // Alternate a good edit (another red each time) and, every tenth, a broken one.
        std::string text = original;
        std::string to = i % 10 == 9 ? "    frag_color = vec4(color, alpha) broken;"
                                     : "    frag_color = vec4(" + std::to_string((i % 200) / 200.0) + ", color.gb, alpha);";
        text.replace(text.find(line), line.size(), to);
        std::ofstream(dir / "shell.frag", std::ios::trunc) << text;
        diags.clear();
        bool ok = r->reload_shaders(p, diags);
        EXPECT_EQ(ok, i % 10 != 9) << i;
    };
    const int warmup = std::min(50, cycles / 4);
    for (int i = 0; i < warmup; ++i) edit(i);
    draw(*r, p);
    auto objects_before = live_program_and_shader_objects();
    long kib_before = resident_kib();
    for (int i = warmup; i < cycles; ++i) {
        edit(i);
        if (i % 100 == 0) draw(*r, p);  // the JIT'd variants of drawn programs count too
    }
    edit(cycles);  // end on a good build
    draw(*r, p);
    auto objects_after = live_program_and_shader_objects();
    long kib_after = resident_kib();
    std::printf("[ figures  ] %d cycles: programs %d -> %d, shaders %d -> %d, resident %ld -> %ld KiB\n", cycles,
                objects_before.first, objects_after.first, objects_before.second, objects_after.second, kib_before,
                kib_after);
    // Not growing: programs that were current when deleted may still count at one
    // moment and not at the next, so fewer is fine; a leak would add one per cycle.
    EXPECT_LE(objects_after.first, objects_before.first);
    EXPECT_LE(objects_after.second, objects_before.second);
    // Flat: allocator noise and caches warm up by a few MiB at most; a leaked program
    // per cycle would be tens of MiB over a thousand. Under AddressSanitizer freed
    // memory sits in its quarantine (hundreds of MiB), so the resident size says
    // nothing there; LeakSanitizer checks the heap at exit instead.
    if (!kAddressSanitizer) {
        EXPECT_LT(kib_after - kib_before, 16 * 1024);
    }
}

TEST(ShaderReload, AnnotatedUniformsAppearAreUploadedAndLeaveWithTheirUniform) {
    ShaderCopy copy("shader-params");
    const fs::path& dir = copy.dir;
    Renderer* r = copy.renderer.get();
    ASSERT_NE(r, nullptr);
    std::vector<ShaderDiagnostic> diags;
    auto names = [&] {
        std::vector<std::string> n;
        for (const ShaderParamDecl& d : r->shader_params()) n.push_back(d.name);
        return n;
    };
    // The shipped shaders declare five: two in lighting.glsl, the stripes in markings.glsl.
    const std::vector<std::string> stripes = {"u_stripes", "u_stripe_count", "u_stripe_waviness"};
    auto with_stripes = [&](std::vector<std::string> n) {
        n.insert(n.end(), stripes.begin(), stripes.end());
        return n;
    };
    EXPECT_EQ(names(), with_stripes({"u_tint", "u_tip_gloss"}));
    EXPECT_TRUE(r->shader_param_issues().empty());
    Look p;
    p.view.silhouette = Silhouette::none;
    Image neutral = draw(*r, p);
    p.shader_params["u_tint"] = {{0.2f, 1.0f, 0.2f}, false};
    Image green = draw(*r, p);
    EXPECT_LT(centre(green)[0], centre(neutral)[0]) << "the tint reaches the shader";
    EXPECT_GE(centre(green)[1], centre(neutral)[1] - 2);

    // A new one declared in a file, a malformed one reported with its line, and the
    // tint removed from the shader: it leaves the list, its value stays in the look.
    replace_in(dir / "lighting.glsl", "uniform vec3 u_tint;        // @color default=1,1,1 label=\"Tint\"",
               "const vec3 u_tint = vec3(1.0);\nuniform float u_glow; // @param min=0 max=1 default=0\n"
               "uniform float u_broken; // @param min=1 max=0");
    replace_in(dir / "lighting.glsl", "    vec3 base_color = u_tint *", "    vec3 base_color = (u_tint + u_glow) *");
    diags.clear();
    ASSERT_TRUE(r->reload_shaders(p, diags)) << (diags.empty() ? "" : diags[0].to_string());
    EXPECT_EQ(names(), with_stripes({"u_glow", "u_tip_gloss"}));
    ASSERT_EQ(r->shader_param_issues().size(), 1u);
    EXPECT_NE(r->shader_param_issues()[0].find("lighting.glsl:"), std::string::npos) << r->shader_param_issues()[0];
    EXPECT_NE(r->shader_param_issues()[0].find("min must be below max"), std::string::npos);
    EXPECT_EQ(p.shader_params.count("u_tint"), 1u);
    EXPECT_EQ(draw(*r, p).rgba, neutral.rgba) << "u_glow defaults to 0, the tint is a constant 1 now";
}

TEST(ShaderReload, AnimatedWhenTheWindOrAnEditedShaderReadsTheTime) {
    // The editor draws a still look once and shows it until something changes; what
    // moves with time must keep being drawn: the wind, and an artist's own use of
    // u_time in a shader.
    ShaderCopy copy("animated");
    Renderer* r = copy.renderer.get();
    ASSERT_NE(r, nullptr);
    Look still;
    still.motion.wind_strength = 0.0f;
    still.motion.gravity = 0.0f;
    EXPECT_FALSE(r->animated(still));
    Look windy = still;
    windy.motion.wind_strength = 0.6f;
    EXPECT_TRUE(r->animated(windy));
    // The same still look, once shell.frag pulses with the time.
    replace_in(copy.dir / "shell.frag", "uniform int u_pass;", "uniform int u_pass;\nuniform float u_time;");
    replace_in(copy.dir / "shell.frag", "    frag_color = vec4(color, alpha);",
               "    frag_color = vec4(color * (0.75 + 0.25 * sin(u_time)), alpha);");
    std::vector<ShaderDiagnostic> diags;
    ASSERT_TRUE(r->reload_shaders(still, diags)) << (diags.empty() ? "" : diags[0].to_string());
    EXPECT_TRUE(r->animated(still));
}
