// shader_diagnostic.cpp: formatting and de-duplicating diagnostics (see header).
#include "renderer/shader_diagnostic.hpp"

#include <algorithm>

namespace furlab {

std::string ShaderDiagnostic::to_string() const {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    return s + ": " + severity + ": " + message;
}

std::vector<ShaderDiagnostic> unique_diagnostics(const std::vector<ShaderDiagnostic>& diags) {
    std::vector<ShaderDiagnostic> out;
    std::vector<std::string> seen;
    for (const ShaderDiagnostic& d : diags) {
        std::string line = d.to_string();
        if (std::find(seen.begin(), seen.end(), line) != seen.end()) continue;
        seen.push_back(std::move(line));
        out.push_back(d);
    }
    return out;
}

}  // namespace furlab
