// shader_validate.cpp: glslang over the shader folder (see header).
#include "live/shader_validate.hpp"

#include "params/fur_params.hpp"
#include "renderer/program_table.hpp"
#include "renderer/shader_log.hpp"
#include "renderer/shader_source.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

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

}  // namespace

std::vector<std::string> all_variant_defines() {
    // Every combination of the defines variant_defines writes, as it writes them:
    // bit i of the combination's number is the value of names[i].
    const std::vector<std::string> names = variant_define_names();
    std::vector<std::string> variants;
    for (unsigned bits = 0; bits < (1u << names.size()); ++bits) {
        std::string defines;
        for (size_t i = 0; i < names.size(); ++i)
            defines += "#define " + names[i] + ((bits >> i) & 1u ? " 1\n" : " 0\n");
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
            for (const std::string& defines : program.variants ? variants : std::vector<std::string>{""})
                all_ok &= check_stage(stage, *src, defines, seen, diagnostics);
        }
    }
    return all_ok;
}

}  // namespace furlab
