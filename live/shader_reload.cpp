// shader_reload.cpp: glslang, then GL (see header).
#include "live/shader_reload.hpp"

#include "live/shader_validate.hpp"

#include <chrono>

namespace furlab {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

ReloadResult reload_shader_dir(Renderer& renderer, const Look& params, const std::filesystem::path& dir) {
    ReloadResult r;
    std::vector<ShaderDiagnostic> diags;
    auto t0 = std::chrono::steady_clock::now();
    bool valid = validate_shader_dir(dir, {variant_defines(params)}, diags);
    r.validate_ms = ms_since(t0);
    if (valid) {
        t0 = std::chrono::steady_clock::now();
        r.ok = renderer.reload_shaders(params, diags, dir);
        r.build_ms = ms_since(t0);
    }
    // Warnings of a good build stay quiet.
    if (r.ok) return r;
    r.diagnostics = unique_diagnostics(diags);
    for (const ShaderDiagnostic& d : r.diagnostics) r.errors.push_back(d.to_string());
    return r;
}

}  // namespace furlab
