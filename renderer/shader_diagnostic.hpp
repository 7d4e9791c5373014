// shader_diagnostic.hpp: a compiler message placed on a file and line of the shader
// folder, as the GL driver and glslang both report them once parsed. Plain data, no
// GL: the live-editing library and the UI use it without knowing about programs.
#pragma once

#include <string>
#include <vector>

namespace furlab {

struct ShaderDiagnostic {
    std::string file;  // file name as given (e.g. "shaders/shell.frag")
    int line = 0;      // 1-based; 0 when the driver gave none (link errors)
    std::string severity;  // "error" or "warning"
    std::string message;
    std::string to_string() const;  // "file:line: error: message"
};

// Each diagnostic once, in order: programs that include the same file (the shells and
// the fins both include lighting.glsl) report its error once each.
std::vector<ShaderDiagnostic> unique_diagnostics(const std::vector<ShaderDiagnostic>& diags);

}  // namespace furlab
