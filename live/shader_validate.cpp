// shader_validate.cpp: glslang over the shader folder (see header).
#include "live/shader_validate.hpp"

#include "params/fur_params.hpp"
#include "renderer/program_table.hpp"
#include "renderer/shader_log.hpp"
#include "renderer/shader_source.hpp"
#include "renderer/uniform_blocks.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <mutex>
#include <set>
#include <utility>

namespace furlab {

namespace {

bool check_stage(EShLanguage stage, ShaderSource src, const std::string& defines, std::set<std::string>& seen,
                 std::vector<ShaderDiagnostic>& diagnostics) {
    src.insert_after_first_line(defines);
    glslang::TShader shader(stage);
    const char* text = src.text.c_str();
    shader.setStrings(&text, 1);
    bool ok = shader.parse(GetDefaultResources(), 330, ECoreProfile, false, false, EShMsgDefault);
    for (const ShaderDiagnostic& d : parse_glslang_log(shader.getInfoLog(), src)) {
        // glslang's "'' : compilation terminated" follows an error and says nothing
        // more (it stops after undeclared names); the error before it is the news.
        if (d.message.find("compilation terminated") != std::string::npos) continue;
        if (seen.insert(d.to_string()).second) diagnostics.push_back(d);
    }
    return ok;
}

// The fur program `info`'s uniform blocks as glslang lays them out (std140, as the
// driver must), checked as the renderer checks the driver's: a member furlab writes
// nothing to, a mistyped one, a setting left a plain uniform (renderer/uniform_blocks.hpp).
// Linked once, with `defines`: blocks.glsl has no #if, so one variant tells.
void check_blocks(const ProgramInfo& info, const std::filesystem::path& dir, const std::string& defines,
                  std::set<std::string>& seen, std::vector<ShaderDiagnostic>& diagnostics) {
    ShaderSourceError error;
    auto vs = load_shader_source(dir / info.vert, error);
    auto fs = vs ? load_shader_source(dir / info.frag, error) : std::nullopt;
    if (!vs || !fs) return;  // said by the stages' own check
    vs->insert_after_first_line(defines);
    fs->insert_after_first_line(defines);
    glslang::TShader vert(EShLangVertex), frag(EShLangFragment);
    const char* vt = vs->text.c_str();
    const char* ft = fs->text.c_str();
    vert.setStrings(&vt, 1);
    frag.setStrings(&ft, 1);
    if (!vert.parse(GetDefaultResources(), 330, ECoreProfile, false, false, EShMsgDefault) ||
        !frag.parse(GetDefaultResources(), 330, ECoreProfile, false, false, EShMsgDefault))
        return;  // said by the stages' own check
    glslang::TProgram program;
    program.addShader(&vert);
    program.addShader(&frag);
    if (!program.link(EShMsgDefault) ||
        !program.buildReflection(EShReflectionAllBlockVariables | EShReflectionBasicArraySuffix))
        return;
    BlockLayout frame, coat;
    std::vector<std::string> plain;
    for (int b = 0; b < program.getNumUniformBlocks(); ++b) {
        const glslang::TObjectReflection& block = program.getUniformBlock(b);
        if (block.name == kFrameBlock) frame.size = block.size;
        if (block.name == kCoatBlock) coat.size = block.size;
    }
    for (int i = 0; i < program.getNumUniformVariables(); ++i) {
        const glslang::TObjectReflection& u = program.getUniform(i);
        std::string name = u.name;
        if (name.ends_with("[0]")) name.resize(name.size() - 3);
        if (u.index < 0) {
            plain.push_back(name);
            continue;
        }
        const std::string& block = program.getUniformBlock(u.index).name;
        BlockLayout* layout = block == kFrameBlock ? &frame : block == kCoatBlock ? &coat : nullptr;
        if (!layout) continue;
        // std140 puts a mat4's columns 16 bytes apart; glslang does not say it.
        layout->members.push_back({name, u.offset, u.glDefineType, std::max(u.size, 1), u.arrayStride,
                                   u.glDefineType == GL_FLOAT_MAT4 ? 16 : 0});
    }
    for (const std::string& p : block_problems(frame, coat, plain, info.reads_coat)) {
        ShaderDiagnostic d = make_diagnostic((dir / "blocks.glsl").string(), 0, "error", std::string(info.name) + ": " + p);
        if (seen.insert(d.to_string()).second) diagnostics.push_back(std::move(d));
    }
}

}  // namespace

// The switches that add light and touch no other switch's code: spread over the
// others' combinations rather than multiplied with them.
const char* const kSpread[] = {"FURLAB_RIG", "FURLAB_ENV", "FURLAB_SHADOWS", "FURLAB_SELF_SHADOW"};

unsigned spread_set(unsigned bits) {
    // One of the fifteen sets with a switch on, scattered over the others' combinations
    // by a multiplicative hash (Knuth's): with any other switch held at either value,
    // the rest of them still meet all fifteen (tested). The count of the others on
    // (mod 8, as for three switches) cannot: with eight others, one held on, the count
    // reaches 0 mod 8 only with all of them on.
    return 1u + ((bits * 2654435761u) >> 20) % 15u;
}

std::vector<std::string> all_variant_defines() {
    // The defines variant_defines writes, as it writes them. Every combination of all
    // but the spread switches, with those off (every look that uses none of them
    // compiles one of these); then every combination again with the spread switches
    // set by spread_set() of the others, so that each value of each other switch
    // meets each of their sixteen combinations. Their whole product would be sixteen
    // times the compiles (minutes for `shaders check` here).
    const std::vector<std::string> names = variant_define_names();
    auto spread_bit = [](const std::string& n) {
        for (size_t i = 0; i < std::size(kSpread); ++i)
            if (n == kSpread[i]) return static_cast<int>(i);
        return -1;
    };
    std::vector<std::string> others;
    for (const std::string& n : names)
        if (spread_bit(n) < 0) others.push_back(n);
    std::vector<std::string> variants;
    for (int spread = 0; spread < 2; ++spread)
        for (unsigned bits = 0; bits < (1u << others.size()); ++bits) {
            const unsigned set = spread ? spread_set(bits) : 0u;
            std::string defines;
            for (const std::string& n : names) {
                const int s = spread_bit(n);
                bool on = s >= 0 && ((set >> s) & 1u);
                for (size_t i = 0; i < others.size(); ++i)
                    if (others[i] == n) on = (bits >> i) & 1u;
                defines += "#define " + n + (on ? " 1\n" : " 0\n");
            }
            variants.push_back(std::move(defines));
        }
    return variants;
}

bool validate_shader_dir(const std::filesystem::path& dir, const std::vector<std::string>& variants,
                         std::vector<ShaderDiagnostic>& diagnostics) {
    // Once per process; glslang's own teardown is left to exit.
    static std::once_flag init;
    std::call_once(init, [] { glslang::InitializeProcess(); });
    bool all_ok = true;
    std::set<std::string> seen;
    for (const ProgramInfo& program : kProgramTable) {
        for (const auto& [file, stage] : {std::pair{program.vert, EShLangVertex}, std::pair{program.frag, EShLangFragment}}) {
            ShaderSourceError error;
            auto src = load_shader_source(dir / file, error);
            if (!src) {
                ShaderDiagnostic d = diagnostic_from_source_error(error);
                if (seen.insert(d.to_string()).second) diagnostics.push_back(std::move(d));
                all_ok = false;
                continue;
            }
            for (const std::string& defines : program.variants ? variants : std::vector<std::string>{""}) {
                // A row built only for self-shadowing looks is checked with those.
                if (program.self_shadow_only && defines.find("#define FURLAB_SELF_SHADOW 1\n") == std::string::npos)
                    continue;
                all_ok &= check_stage(stage, *src, defines + std::string(program.defines), seen, diagnostics);
            }
        }
        // The blur is no fur program: it reads no blocks.
        if (all_ok && !is_post(program.id)) {
            const size_t before = diagnostics.size();
            check_blocks(program, dir,
                         (program.variants && !variants.empty() ? variants.front() : "") + std::string(program.defines),
                         seen, diagnostics);
            all_ok &= diagnostics.size() == before;
        }
    }
    return all_ok;
}

}  // namespace furlab
