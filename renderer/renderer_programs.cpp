// renderer_programs.cpp: the Renderer's programs: building the rows of the program
// table (program_table.hpp) per feature variant, the hot reload that keeps what did
// not change, binding a program with its uniforms, and the scan of the shaders' own
// annotated parameters. The passes that draw with them are elsewhere (renderer.cpp).
#include "renderer/renderer_parts.hpp"

#include "geometry/noise.hpp"
#include "renderer/param_uniforms.hpp"
#include "renderer/shader_files.hpp"
#include "params/strand_grid.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace furlab {
namespace {

ShaderProgram build(const ProgramInfo& info, const std::filesystem::path& dir, const std::string& defines,
                    std::vector<ShaderDiagnostic>& diagnostics) {
    const std::vector<std::string> feedback(info.feedback.begin(), info.feedback.end());
    return ShaderProgram::from_files(dir / info.vert, dir / info.frag, diagnostics, feedback, defines);
}

}  // namespace

const ShaderProgram& Renderer::program(const ProgramSet& variant, ProgramId id) const {
    return kProgramTable[index_of(id)].variants ? variant[index_of(id)] : fixed_[index_of(id)];
}

const Renderer::ProgramSet* Renderer::programs_for(const FurParams& params,
                                                   std::vector<ShaderDiagnostic>& diagnostics) {
    const unsigned key = variant_key(params);
    if (auto it = variants_.find(key); it != variants_.end()) return &it->second;
    ProgramSet p = build_variant(params, diagnostics);
    for (const ProgramInfo& info : kProgramTable)
        if (info.variants && in_method(info, params.method) && !p[index_of(info.id)]) return nullptr;
    return &variants_.emplace(key, std::move(p)).first->second;
}

Renderer::ProgramSet Renderer::build_variant(const FurParams& params,
                                             std::vector<ShaderDiagnostic>& diagnostics) const {
    const std::string defines = variant_defines(params);
    ProgramSet p;
    // Every variant program is built even after one fails: the artist sees all errors.
    for (const ProgramInfo& info : kProgramTable)
        if (info.variants && in_method(info, params.method))
            p[index_of(info.id)] = build(info, shader_dir_, defines, diagnostics);
    return p;
}

bool Renderer::reload_shaders(const FurParams& current, std::vector<ShaderDiagnostic>& diagnostics,
                              const std::filesystem::path& dir) {
    const std::filesystem::path previous = shader_dir_;
    shader_dir_ = dir;
    if (reload_shaders(current, diagnostics)) return true;
    shader_dir_ = previous;  // later variants still build from the last good folder
    return false;
}

bool Renderer::reload_shaders(const FurParams& asked, std::vector<ShaderDiagnostic>& diagnostics) {
    // The variant the next frame draws with: the model's colour texture included.
    const std::optional<FurParams> patched = with_model_maps(asked, model_for(asked));
    const FurParams& current = patched ? *patched : asked;
    // Only the variant in use is built now (the next frame needs it, and the reload's
    // latency is the artist's wait); the others are rebuilt from the new files when
    // next asked for. A program whose files did not change is kept: rebuilding it
    // would cost a compile now and, on llvmpipe, another at its first draw.
    const std::string variant = variant_defines(current);
    auto it = variants_.find(variant_key(current));
    ProgramSet* old_variant = it == variants_.end() ? nullptr : &it->second;
    struct Slot {
        ShaderProgram* old = nullptr;
        ShaderProgram fresh;
        bool keep = false;
    };
    std::array<Slot, kProgramCount> slots;
    bool ok = true;
    for (const ProgramInfo& info : kProgramTable) {
        Slot& slot = slots[index_of(info.id)];
        if (info.variants && !in_method(info, current.method)) continue;  // not in this variant
        const std::string& defines = info.variants ? variant : std::string();
        slot.old = info.variants ? (old_variant ? &(*old_variant)[index_of(info.id)] : nullptr) : &fixed_[index_of(info.id)];
        slot.keep = slot.old && slot.old->built_from(shader_dir_ / info.vert, shader_dir_ / info.frag, defines);
        if (slot.keep) continue;
        slot.fresh = build(info, shader_dir_, defines, diagnostics);
        ok &= static_cast<bool>(slot.fresh);
    }
    if (!ok) return false;  // the programs in use stay as they are
    ProgramSet fresh;
    last_reload_kept_ = 0;
    for (const ProgramInfo& info : kProgramTable) {
        Slot& slot = slots[index_of(info.id)];
        ShaderProgram taken = slot.keep ? std::move(*slot.old) : std::move(slot.fresh);
        (info.variants ? fresh : fixed_)[index_of(info.id)] = std::move(taken);
        last_reload_kept_ += slot.keep ? 1 : 0;
    }
    scan_shader_params(fresh);
    variants_.clear();
    variants_.emplace(variant_key(current), std::move(fresh));
    return true;
}

void Renderer::use(const ShaderProgram& prog, const FurParams& p, const glm::mat4& view_proj, const glm::vec3& eye,
                   const glm::mat4& model_matrix, double time) {
    glUseProgram(prog.id());
    upload_field_uniforms(prog, p);
    upload_shader_params(prog, p);
    // The s term's frequency, rounded so the pattern closes where s wraps (fur.glsl).
    glUniform1f(prog.uniform("u_frequency_s"), wrapped_s_frequency(p.frequency));
    glUniformMatrix4fv(prog.uniform("u_model_matrix"), 1, GL_FALSE, glm::value_ptr(model_matrix));
    glUniformMatrix4fv(prog.uniform("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniform3fv(prog.uniform("u_eye_pos"), 1, glm::value_ptr(eye));
    // Seconds wrap every hour: float time loses the wind's sub-frame precision past that.
    glUniform1f(prog.uniform("u_time"), static_cast<float>(std::fmod(time, 3600.0)));
    // The lag's drag in the units of wind.glsl's force: lag / length, so a lag of one
    // fur length bends a tip by the arc's full quarter turn. Exactly zero without
    // inertia, so such frames are the ones drawn before inertia existed.
    const float lag_scale = p.inertia > 0 ? p.inertia / std::max(p.length, 1e-3f) : 0.0f;
    const glm::vec3 lag_rotation = lag_scale > 0 ? lag_.rotation * lag_scale : glm::vec3(0.0f);
    const glm::vec3 lag_offset = lag_scale > 0 ? lag_.offset * lag_scale : glm::vec3(0.0f);
    glUniform3fv(prog.uniform("u_lag_rotation"), 1, glm::value_ptr(lag_rotation));
    glUniform3fv(prog.uniform("u_lag_offset"), 1, glm::value_ptr(lag_offset));
    glUniform3fv(prog.uniform("u_lag_center"), 1, glm::value_ptr(lag_.center));
    glUniform1i(prog.uniform("u_noise_texture"), kNoiseUnit);
    glUniform1i(prog.uniform("u_noise_cells"), noise_cells(noise_size_ > 0 ? noise_size_ : 16));
    // The strands pattern's grid and reach (params/strand_grid.hpp).
    const StrandGrid grid = strand_grid(p);
    glUniform2f(prog.uniform("u_strand_cells"), grid.cells_s, grid.cells_t);
    glUniform1f(prog.uniform("u_strand_reach"), grid.reach);
    // The tables depend on these parameters only: rebuilt when one of them changes, not
    // for every program every frame.
    const std::array<float, 10> key{static_cast<float>(p.shells), p.sharpness, p.density, p.normal_tilt,
                                    static_cast<float>(p.pattern), p.thickness, p.taper, p.length_variation,
                                    p.strand_jitter, grid.reach};
    // A few kept: the coats of a look take turns layer by layer (renderer_coats.cpp).
    auto found = subpixel_.find(key);
    if (found == subpixel_.end()) {
        if (subpixel_.size() >= 2 * kMaxCoats) subpixel_.clear();
        found = subpixel_.emplace(key, subpixel_tables(p)).first;
    }
    const SubpixelTables& sub = found->second;
    glUniform1fv(prog.uniform("u_subpixel_alpha"), static_cast<GLsizei>(sub.layer_alpha.size()), sub.layer_alpha.data());
    glUniform1fv(prog.uniform("u_subpixel_mean"), static_cast<GLsizei>(sub.layer_mean.size()), sub.layer_mean.data());
    glUniform1f(prog.uniform("u_tilt_spread"), sub.tilt_spread);
}

void Renderer::scan_shader_params(const ProgramSet& variant) {
    shader_params_.clear();
    shader_param_issues_.clear();
    const ShaderProgram& shell = variant[index_of(ProgramId::shell)];
    const ShaderProgram& fin = variant[index_of(ProgramId::fin)];
    for (const auto& file : list_shader_files(shader_dir_)) {
        std::string err;
        auto text = read_text_file(file, err);
        if (!text) continue;
        std::vector<ShaderParamIssue> issues;
        for (ShaderParamDecl& d : parse_shader_params(*text, file.string(), issues)) {
            // Declared but not read by the fur programs (unused, or compiled out):
            // nothing to show.
            if (shell.uniform(d.name) < 0 && fin.uniform(d.name) < 0) continue;
            bool dup = std::any_of(shader_params_.begin(), shader_params_.end(),
                                   [&](const ShaderParamDecl& o) { return o.name == d.name; });
            if (dup) continue;  // an include seen by both stages declares it once
            shader_params_.push_back(std::move(d));
        }
        for (const ShaderParamIssue& i : issues) shader_param_issues_.push_back(i.to_string());
    }
}

void Renderer::upload_shader_params(const ShaderProgram& prog, const FurParams& p) const {
    for (const ShaderParamDecl& d : shader_params_) {
        GLint loc = prog.uniform(d.name);
        if (loc < 0) continue;
        ShaderParamValue v = shader_param_value(d, p.shader_params);
        switch (d.kind) {
        case ShaderParamKind::Float: glUniform1f(loc, v.numbers[0]); break;
        case ShaderParamKind::Color: glUniform3fv(loc, 1, v.numbers.data()); break;
        case ShaderParamKind::Toggle: glUniform1i(loc, v.numbers[0] != 0.0f ? 1 : 0); break;
        }
    }
}

}  // namespace furlab
