// shader_diagnostics_test.cpp: glslang's log and the include expansion's errors
// become bounded diagnostics: hostile names (a 40,000-character #include, a folder
// named like "file:line: ") give a clipped message at the right place, never a
// crash; the shader check covers every variant the field table declares and every
// program of the program table.
#include "live/shader_validate.hpp"
#include "params/fur_params.hpp"
#include "renderer/program_table.hpp"
#include "renderer/shader_log.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <fstream>
#include <set>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

ShaderSource one_file(const std::string& name, int n = 20) {
    ShaderSource s;
    s.files = {name};
    for (int i = 1; i <= n; ++i) s.lines.push_back({0, i});
    return s;
}

// A copy of the shipped shaders in `dir` whose shell.frag includes `name` before
// coat.glsl; returns the line of that #include.
int copy_with_include(const fs::path& dir, const std::string& name) {
    fs::create_directories(dir);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    std::string text = test::read_all(dir / "shell.frag");
    const size_t at = text.find("#include \"coat.glsl\"");
    EXPECT_NE(at, std::string::npos);
    text.insert(at, "#include \"" + name + "\"\n");
    std::ofstream(dir / "shell.frag", std::ios::trunc) << text;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

void expect_bounded(const std::vector<ShaderDiagnostic>& diags) {
    for (const ShaderDiagnostic& d : diags) {
        EXPECT_LE(d.file.size(), kMaxDiagnosticFile);
        EXPECT_LE(d.message.size(), kMaxDiagnosticMessage);
    }
}

}  // namespace

TEST(ShaderDiagnostics, GlslangLogIsPlacedThroughTheLineMap) {
    ShaderSource src;
    src.files = {"shell.frag", "fur.glsl"};
    src.lines = {{0, 1}, {1, 1}, {1, 2}, {0, 3}};
    auto d = parse_glslang_log("ERROR: 0:3: 'x' : undeclared identifier\nWARNING: 0:4: 'y' : unused\n"
                               "ERROR: 1 compilation errors.  No code generated.\n\n",
                               src);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].to_string(), "fur.glsl:2: error: 'x' : undeclared identifier");
    EXPECT_EQ(d[1].to_string(), "shell.frag:3: warning: 'y' : unused");
}

TEST(ShaderDiagnostics, GlslangLinesWithoutAPlaceAreKeptOrDropped) {
    auto d = parse_glslang_log("ERROR: something odd\nnot a message\nERROR: 0:99999999999: 'x' : huge\n",
                               one_file("a.frag"));
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].to_string(), "a.frag: error: something odd");
    // A line number no shader has is not parsed (and cannot overflow): kept whole.
    EXPECT_EQ(d[1].line, 0);
    EXPECT_NE(d[1].message.find("99999999999"), std::string::npos);
}

TEST(ShaderDiagnostics, InfoLogNumbersAreBounded) {
    auto d = parse_info_log("0:99999999999999999999(5): error: far\n0:7(1): error: near\n", one_file("a.frag"));
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].line, 0);
    EXPECT_EQ(d[0].message, "0:99999999999999999999(5): error: far");
    EXPECT_EQ(d[1].to_string(), "a.frag:7: error: near");
}

TEST(ShaderDiagnostics, LongTextIsClippedWithAnEllipsis) {
    const std::string name(40000, 'a');
    const std::string clipped = clip_diagnostic_text(name + "b.glsl", kMaxDiagnosticFile);
    EXPECT_EQ(clipped.size(), kMaxDiagnosticFile);
    EXPECT_NE(clipped.find("..."), std::string::npos);
    EXPECT_EQ(clipped.substr(clipped.size() - 6), "b.glsl") << "the end (the file's own name) is kept";
    EXPECT_EQ(clip_diagnostic_text("short", kMaxDiagnosticFile), "short");
    auto d = parse_info_log("0:1(1): error: " + name, one_file(name));
    ASSERT_EQ(d.size(), 1u);
    expect_bounded(d);
}

TEST(ShaderDiagnostics, FortyThousandCharacterIncludeNameIsAClippedError) {
    const fs::path dir = test::fresh_dir("long-include");
    const int line = copy_with_include(dir, std::string(40000, 'a'));
    std::vector<ShaderDiagnostic> diags;
    EXPECT_FALSE(validate_shader_dir(dir, all_variant_defines(), diags));
    expect_bounded(diags);
    bool found = false;
    for (const ShaderDiagnostic& d : diags)
        found |= d.file == (dir / "shell.frag").string() && d.line == line &&
                 d.message.rfind("in this include: ", 0) == 0 && d.message.find("...") != std::string::npos;
    EXPECT_TRUE(found) << (diags.empty() ? "no diagnostics" : diags[0].to_string());
    fs::remove_all(dir);
}

TEST(ShaderDiagnostics, FolderNamedLikeAPlaceIsNotParsedBack) {
    // load_shader_source's errors used to be text parsed back with a regex and stoi:
    // this name made stoi throw (uncaught: abort).
    const fs::path dir = test::fresh_dir("names") / "s:99999999999: x";
    const int line = copy_with_include(dir, "missing.glsl");
    std::vector<ShaderDiagnostic> diags;
    EXPECT_FALSE(validate_shader_dir(dir, all_variant_defines(), diags));
    ASSERT_FALSE(diags.empty());
    EXPECT_EQ(diags[0].file, (dir / "shell.frag").string());
    EXPECT_EQ(diags[0].line, line);
    EXPECT_NE(diags[0].message.find("missing.glsl: cannot open"), std::string::npos) << diags[0].message;
    fs::remove_all(dir.parent_path());
}

TEST(ShaderDiagnostics, IncludeLinesParse) {
    EXPECT_EQ(parse_include_line("  #include \"fur.glsl\" // x").kind, IncludeLine::include);
    EXPECT_EQ(parse_include_line("  #include \"fur.glsl\" // x").name, "fur.glsl");
    EXPECT_EQ(parse_include_line("#include fur.glsl").kind, IncludeLine::malformed);
    EXPECT_EQ(parse_include_line("#include \"\"").kind, IncludeLine::malformed);
    EXPECT_EQ(parse_include_line("float x; // #include \"no\"").kind, IncludeLine::not_include);
}

TEST(ShaderDiagnostics, ExpansionReadsThroughTheGivenReader) {
    auto read = [](const fs::path& p, std::string& error) -> std::optional<std::string> {
        if (p == "d/main.frag") return "#version 330 core\n#include \"a.glsl\"\nvoid main() {}\n";
        if (p == "d/a.glsl") return "#include \"a.glsl\"\n";  // a cycle
        error = p.string() + ": no such file";
        return std::nullopt;
    };
    ShaderSourceError error;
    EXPECT_FALSE(load_shader_source("d/main.frag", error, read));
    EXPECT_EQ(error.file, "d/main.frag");
    EXPECT_EQ(error.line, 2);
    EXPECT_NE(error.message.find("includes nest deeper than 8"), std::string::npos) << error.message;
}

TEST(ShaderVariants, EveryCombinationOfTheSwitchesAndEachWithEveryCombinationOfTheLightOnes) {
    const std::vector<std::string> names = variant_define_names();
    // FURLAB_NOISE, FURLAB_WIND, FURLAB_MAPS, FURLAB_RIG, FURLAB_ENV, FURLAB_SELF_SHADOW, one per `variant` field of the table
    // (FURLAB_SHADOWS among them) and
    // FURLAB_STRAND_NEAR4.
    size_t variant_fields = 0;
    for (const FieldInfo& f : fields()) variant_fields += f.variant ? 1 : 0;
    EXPECT_EQ(names.size(), 7 + variant_fields);
    const std::vector<std::string> all = all_variant_defines();
    const char* spread[] = {"FURLAB_RIG", "FURLAB_ENV", "FURLAB_SHADOWS", "FURLAB_SELF_SHADOW"};
    const size_t others = size_t{1} << (names.size() - 4);
    // The spread switches off, then every combination again with some of them on.
    EXPECT_EQ(all.size(), 2 * others);
    EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size()) << "all distinct";
    // Each value of each other switch meets each combination of the spread ones.
    for (const std::string& n : names) {
        if (std::find(std::begin(spread), std::end(spread), n) != std::end(spread)) continue;
        for (int v = 0; v < 2; ++v)
            for (int set = 0; set < 16; ++set) {
                std::vector<std::string> want{"#define " + n + " " + std::to_string(v) + "\n"};
                for (int s = 0; s < 4; ++s) want.push_back("#define " + std::string(spread[s]) + " " + std::to_string((set >> s) & 1) + "\n");
                EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const std::string& d) {
                    return std::all_of(want.begin(), want.end(), [&](const std::string& w) { return d.find(w) != std::string::npos; });
                })) << want[0] << " with spread " << set;
            }
    }
    // What the renderer compiles without the rig or an environment is among them,
    // whatever the other switches.
    Look p;
    p.scene.environment = Environment::none;
    p.scene.shadows = false;
    p.scene.self_shadow = 0.0f;
    for (bool on : {false, true}) {
        p.view.antialias = on;
        p.view.noise_in_shader = !on;
        p.motion.wind_strength = on ? 0.5f : 0.0f;
        p.motion.gravity = 0.0f;
        p.coats[0].color_map = on ? "tint.png" : "";
        EXPECT_NE(std::find(all.begin(), all.end(), variant_defines(p)), all.end()) << variant_defines(p);
    }
}

TEST(ProgramTable, RowsNameTheShippedFiles) {
    std::set<std::string_view> names;
    for (const ProgramInfo& info : kProgramTable) {
        EXPECT_TRUE(names.insert(info.name).second) << info.name;
        EXPECT_TRUE(fs::is_regular_file(fs::path(FURLAB_TEST_SHADER_DIR) / info.vert)) << info.vert;
        EXPECT_TRUE(fs::is_regular_file(fs::path(FURLAB_TEST_SHADER_DIR) / info.frag)) << info.frag;
    }
}
