// cmd_shaders.cpp: `furlab shaders check [DIR]`: validates every shader program of
// the folder with glslang (no GL needed, so it runs in CI and on any machine), for
// each feature variant the renderer compiles, and prints the diagnostics as
// file:line: message against the files the artist edits. Exit 0 clean, 1 otherwise.
#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "renderer/shader_files.hpp"
#include "renderer/shader_program.hpp"
#include "renderer/shader_source.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <set>

namespace furlab::cli {

namespace {

const char* kHelp =
    "usage: furlab shaders check [DIR]\n"
    "Validates every shader program in DIR (default: the shader folder furlab uses) with\n"
    "glslang, for every feature variant, and prints file:line: message for each problem.\n"
    "Exit 0 when all compile, 1 otherwise.\n";

struct Pass {
    const char* vert;
    const char* frag;
    bool variants;  // compiled with the feature #defines
};
const Pass kPasses[] = {{"shell.vert", "shell.frag", true},
                        {"fin.vert", "fin.frag", true},
                        {"background_polygon.vert", "background_polygon.frag", false},
                        {"post.vert", "blur.frag", false}};

// glslang's log lines: "ERROR: 0:12: 'x' : undeclared identifier" -> Mesa's shape,
// which parse_info_log maps back through the include line map.
std::string to_mesa_log(const std::string& log) {
    std::string out;
    size_t pos = 0;
    while (pos < log.size()) {
        size_t end = log.find('\n', pos);
        if (end == std::string::npos) end = log.size();
        std::string line = log.substr(pos, end - pos);
        pos = end + 1;
        for (const char* sev : {"ERROR: ", "WARNING: "}) {
            if (line.rfind(sev, 0) != 0) continue;
            std::string rest = line.substr(std::string(sev).size());
            size_t c1 = rest.find(':'), c2 = c1 == std::string::npos ? c1 : rest.find(':', c1 + 1);
            if (c2 == std::string::npos) break;  // e.g. "ERROR: 1 compilation errors."
            std::string msg = rest.substr(c2 + 1);
            while (!msg.empty() && msg.front() == ' ') msg.erase(0, 1);
            out += rest.substr(0, c1) + ":" + rest.substr(c1 + 1, c2 - c1 - 1) + "(1): " +
                   (sev[0] == 'E' ? "error: " : "warning: ") + msg + "\n";
        }
    }
    return out;
}

bool check_stage(EShLanguage stage, ShaderSource src, const std::string& defines, std::set<std::string>& seen,
                 std::ostream& out) {
    src.insert_after_first_line(defines);
    glslang::TShader shader(stage);
    const char* text = src.text.c_str();
    shader.setStrings(&text, 1);
    bool ok = shader.parse(GetDefaultResources(), 330, ECoreProfile, false, false, EShMsgDefault);
    for (const ShaderDiagnostic& d : parse_info_log(to_mesa_log(shader.getInfoLog()), src))
        if (seen.insert(d.to_string()).second) out << d.to_string() << "\n";
    return ok;
}

}  // namespace

int cmd_shaders(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] != "check" || args.size() > 2) {
        (args.empty() || args[0] != "--help" ? err : out) << kHelp;
        return args.size() == 1 && args[0] == "--help" ? kOk : kUsage;
    }
    std::string error;
    auto dir = find_shader_dir(args.size() == 2 ? args[1] : "", error);
    if (!dir) {
        err << "furlab shaders: " << error << "\n";
        return kBadInput;
    }
    glslang::InitializeProcess();
    // Every combination of the feature switches the renderer compiles.
    std::vector<std::string> variants;
    for (int bits = 0; bits < 16; ++bits) {
        FurParams p;
        p.noise_distortion = (bits & 1) ? 0.3f : 0.0f;
        p.noise_frequency_variation = 0.0f;
        p.wind_strength = (bits & 2) ? 0.5f : 0.0f;
        p.gravity = 0.0f;
        p.antialias = bits & 4;
        p.noise_in_shader = bits & 8;
        variants.push_back(variant_defines(p));
    }
    bool all_ok = true;
    std::set<std::string> seen;
    for (const Pass& pass : kPasses) {
        for (const char* file : {pass.vert, pass.frag}) {
            auto src = load_shader_source(*dir / file, error);
            if (!src) {
                out << error << "\n";
                all_ok = false;
                continue;
            }
            const EShLanguage stage = file == pass.vert ? EShLangVertex : EShLangFragment;
            for (const std::string& defines : pass.variants ? variants : std::vector<std::string>{""})
                all_ok &= check_stage(stage, *src, defines, seen, out);
        }
    }
    glslang::FinalizeProcess();
    if (all_ok) out << dir->string() << ": all shaders compile\n";
    return all_ok ? kOk : kBadInput;
}

}  // namespace furlab::cli
