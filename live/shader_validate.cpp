// shader_validate.cpp: glslang over the shader folder (see header).
#include "live/shader_validate.hpp"

#include "params/fur_params.hpp"
#include "renderer/shader_source.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <mutex>
#include <regex>
#include <set>

namespace furlab {

namespace {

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
                 std::vector<ShaderDiagnostic>& diagnostics) {
    src.insert_after_first_line(defines);
    glslang::TShader shader(stage);
    const char* text = src.text.c_str();
    shader.setStrings(&text, 1);
    bool ok = shader.parse(GetDefaultResources(), 330, ECoreProfile, false, false, EShMsgDefault);
    for (const ShaderDiagnostic& d : parse_info_log(to_mesa_log(shader.getInfoLog()), src)) {
        // glslang's "'' : compilation terminated" follows an error and says nothing
        // more (it stops after undeclared names); the error before it is the news.
        if (d.message.find("compilation terminated") != std::string::npos) continue;
        if (seen.insert(d.to_string()).second) diagnostics.push_back(d);
    }
    return ok;
}

// load_shader_source's "file:line: message" (or "file: message") as a diagnostic.
ShaderDiagnostic diagnostic_from_error(const std::string& error) {
    static const std::regex with_line(R"(^(.*?):(\d+): (.*)$)"), without(R"(^(.*?): (.*)$)");
    ShaderDiagnostic d;
    d.severity = "error";
    std::smatch m;
    if (std::regex_match(error, m, with_line)) {
        d.file = m[1];
        d.line = std::stoi(m[2]);
        d.message = m[3];
    } else if (std::regex_match(error, m, without)) {
        d.file = m[1];
        d.message = m[2];
    } else {
        d.file = "?";
        d.message = error;
    }
    return d;
}

}  // namespace

std::vector<std::string> all_variant_defines() {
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
    return variants;
}

bool validate_shader_dir(const std::filesystem::path& dir, const std::vector<std::string>& variants,
                         std::vector<ShaderDiagnostic>& diagnostics) {
    // Once per process; glslang's own teardown is left to exit.
    static std::once_flag init;
    std::call_once(init, [] { glslang::InitializeProcess(); });
    bool all_ok = true;
    std::set<std::string> seen;
    for (const Pass& pass : kPasses) {
        for (const char* file : {pass.vert, pass.frag}) {
            std::string error;
            auto src = load_shader_source(dir / file, error);
            if (!src) {
                diagnostics.push_back(diagnostic_from_error(error));
                all_ok = false;
                continue;
            }
            const EShLanguage stage = file == pass.vert ? EShLangVertex : EShLangFragment;
            for (const std::string& defines : pass.variants ? variants : std::vector<std::string>{""})
                all_ok &= check_stage(stage, *src, defines, seen, diagnostics);
        }
    }
    return all_ok;
}

}  // namespace furlab
