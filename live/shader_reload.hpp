// shader_reload.hpp: one hot reload of the shader folder, as the editor and the
// latency benchmark do it: glslang validates the variant in use first (so a broken
// file never reaches the driver), then GL compiles and links it; only programs that
// pass both replace the ones drawing. Messages are file:line against the edited files,
// each once (programs that include the same file report its error once each).
#pragma once

#include "renderer/renderer.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace furlab {

struct ReloadResult {
    bool ok = false;
    std::vector<std::string> errors;  // "file:line: error: message", each once
    std::vector<ShaderDiagnostic> diagnostics;  // the same, structured (the editor marks lines)
    double validate_ms = 0, build_ms = 0;
};

ReloadResult reload_shader_dir(Renderer& renderer, const Look& params, const std::filesystem::path& dir);

}  // namespace furlab
