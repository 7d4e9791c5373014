// renderer_programs.cpp: the Renderer's programs: building the rows of the program
// table (program_table.hpp) per feature variant, the hot reload that keeps what did
// not change, binding a program with its uniforms, and the scan of the shaders' own
// annotated parameters. The passes that draw with them are elsewhere (renderer.cpp).
#include "renderer/renderer_parts.hpp"

#include "geometry/noise.hpp"
#include "params/color_space.hpp"
#include "renderer/shader_files.hpp"
#include "renderer/uniform_blocks.hpp"
#include "params/strand_grid.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace furlab {
namespace {

}  // namespace

ShaderProgram build_program(const ProgramInfo& info, const std::filesystem::path& dir, const std::string& defines,
                            std::vector<ShaderDiagnostic>& diagnostics) {
    const std::vector<std::string> feedback(info.feedback.begin(), info.feedback.end());
    ShaderProgram prog =
        ShaderProgram::from_files(dir / info.vert, dir / info.frag, diagnostics, feedback, defines + std::string(info.defines));
    if (!prog) return prog;
    // A block member furlab writes nothing to would read zero: refused like a compile
    // error, naming the member, so the last good programs keep drawing.
    // (The blur is no fur program: it reads its own uniforms, set by the post pass.)
    const std::vector<std::string> problems =
        is_post(info.id) ? std::vector<std::string>{} : block_problems(prog, info.reads_coat);
    for (const std::string& p : problems)
        diagnostics.push_back(make_diagnostic((dir / "blocks.glsl").string(), 0, "error",
                                              std::string(info.name) + ": " + p));
    if (!problems.empty()) return {};
    prepare_program(prog);
    return prog;
}

namespace {

// One frame block serves every program of a frame, and a coat's block its shells,
// fins and polygon: each program must lay both out as `ref` does. False with the
// error when one does not (an `#if` in blocks.glsl, or a block declared elsewhere).
bool blocks_agree(std::span<const ShaderProgram* const> programs, const ShaderProgram& ref,
                  const std::filesystem::path& dir, std::vector<ShaderDiagnostic>& diagnostics) {
    for (const ShaderProgram* prog : programs) {
        if (!prog || !*prog || !ref) continue;
        for (const char* name : {kFrameBlock, kCoatBlock}) {
            const BlockLayout &a = prog->block(name), &b = ref.block(name);
            if (!a || !b || a == b) continue;
            diagnostics.push_back(make_diagnostic((dir / "blocks.glsl").string(), 0, "error",
                                                  std::string("the block ") + name +
                                                      " is laid out differently in two programs: declare it in "
                                                      "blocks.glsl only, without #if"));
            return false;
        }
    }
    return true;
}

}  // namespace

const ShaderProgram& Renderer::program(const ProgramSet& variant, ProgramId id) const {
    return kProgramTable[index_of(id)].variants ? variant[index_of(id)] : fixed_[index_of(id)];
}

const Renderer::ProgramSet* Renderer::programs_for(const Look& params,
                                                   std::vector<ShaderDiagnostic>& diagnostics) {
    const unsigned key = variant_key(params);
    if (auto it = variants_.find(key); it != variants_.end()) return &it->second;
    ProgramSet p = build_variant(params, diagnostics);
    for (const ProgramInfo& info : kProgramTable)
        if (info.variants && in_variant(info, params) && !p[index_of(info.id)]) return nullptr;
    std::vector<const ShaderProgram*> all;
    for (const ShaderProgram& prog : p) all.push_back(&prog);
    all.push_back(&fixed_[index_of(ProgramId::background_polygon)]);
    all.push_back(&fixed_[index_of(ProgramId::ground)]);
    if (!variants_.empty()) all.push_back(&variants_.begin()->second[index_of(ProgramId::shell)]);
    if (!blocks_agree(all, p[index_of(ProgramId::shell)], shader_dir_, diagnostics)) return nullptr;
    return &variants_.emplace(key, std::move(p)).first->second;
}

Renderer::ProgramSet Renderer::build_variant(const Look& params,
                                             std::vector<ShaderDiagnostic>& diagnostics) const {
    const std::string defines = variant_defines(params);
    ProgramSet p;
    // Every variant program is built even after one fails: the artist sees all errors,
    // each once (the opacity program reads the shell program's files).
    std::vector<ShaderDiagnostic> all;
    for (const ProgramInfo& info : kProgramTable)
        if (info.variants && in_variant(info, params))
            p[index_of(info.id)] = build_program(info, shader_dir_, defines, all);
    for (ShaderDiagnostic& d : all)
        if (std::none_of(diagnostics.begin(), diagnostics.end(),
                         [&](const ShaderDiagnostic& o) { return o.to_string() == d.to_string(); }))
            diagnostics.push_back(std::move(d));
    return p;
}

bool Renderer::reload_shaders(const Look& current, std::vector<ShaderDiagnostic>& diagnostics,
                              const std::filesystem::path& dir) {
    const std::filesystem::path previous = shader_dir_;
    shader_dir_ = dir;
    if (reload_shaders(current, diagnostics)) return true;
    shader_dir_ = previous;  // later variants still build from the last good folder
    return false;
}

bool Renderer::reload_shaders(const Look& asked, std::vector<ShaderDiagnostic>& diagnostics) {
    // The variant the next frame draws with: the model's colour texture included.
    const std::optional<Look> patched = with_model_maps(asked, model_for(asked));
    const Look& current = patched ? *patched : asked;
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
        if (info.variants && !in_variant(info, current)) continue;  // not in this variant
        const std::string& defines = info.variants ? variant : std::string();
        slot.old = info.variants ? (old_variant ? &(*old_variant)[index_of(info.id)] : nullptr) : &fixed_[index_of(info.id)];
        slot.keep = slot.old && slot.old->built_from(shader_dir_ / info.vert, shader_dir_ / info.frag,
                                                     defines + std::string(info.defines));
        if (slot.keep) continue;
        slot.fresh = build_program(info, shader_dir_, defines, diagnostics);
        ok &= static_cast<bool>(slot.fresh);
    }
    if (!ok) return false;  // the programs in use stay as they are
    {
        std::vector<const ShaderProgram*> all;
        const ShaderProgram* shell = nullptr;
        for (const ProgramInfo& info : kProgramTable) {
            const Slot& slot = slots[index_of(info.id)];
            const ShaderProgram* now = slot.keep ? slot.old : &slot.fresh;
            all.push_back(now);
            if (info.id == ProgramId::shell) shell = now;
        }
        if (shell && !blocks_agree(all, *shell, shader_dir_, diagnostics)) return false;
    }
    ProgramSet fresh;
    last_reload_kept_ = 0;
    for (const ProgramInfo& info : kProgramTable) {
        Slot& slot = slots[index_of(info.id)];
        ShaderProgram taken = slot.keep ? std::move(*slot.old) : std::move(slot.fresh);
        (info.variants ? fresh : fixed_)[index_of(info.id)] = std::move(taken);
        last_reload_kept_ += slot.keep ? 1 : 0;
    }
    scan_shader_params(fresh);
    shadow_drawn_.reset();
    variants_.clear();
    variants_.emplace(variant_key(current), std::move(fresh));
    return true;
}

void Renderer::upload_frame_block(const ShaderProgram& prog, const Look& look, const glm::mat4& view_proj,
                                  const glm::vec3& eye, const glm::mat4& model_matrix) {
    FrameValues v;
    v.view_proj = view_proj;
    v.model_matrix = model_matrix;
    v.eye = eye;
    v.lag_center = lag_.center;
    v.noise_cells = noise_cells(noise_size_ > 0 ? noise_size_ : 16);
    v.shadow_matrix = shadow_matrix_;
    v.opacity_bounds = opacity_bounds(look);
    blocks_.upload_frame(prog.block(kFrameBlock), look, v);
    blocks_.clear_coats();
}

void Renderer::add_coat_block(const ShaderProgram& prog, const Look& p) {
    const Coat& c = p.coats[0];  // the one coat of a coat_params look
    CoatValues v;
    // The lag's drag in the units of wind.glsl's force: lag / length, so a lag of one
    // fur length bends a tip by the arc's full quarter turn. Exactly zero without
    // inertia, so such frames are the ones drawn before inertia existed.
    const float lag_scale = p.motion.inertia > 0 ? p.motion.inertia / std::max(c.length, 1e-3f) : 0.0f;
    v.lag_rotation = lag_scale > 0 ? lag_.rotation * lag_scale : glm::vec3(0.0f);
    v.lag_offset = lag_scale > 0 ? lag_.offset * lag_scale : glm::vec3(0.0f);
    v.skin_lag = lag_scale;  // each root's own drag, from the skinning pass (renderer_skin.cpp)
    // The tables depend on these parameters only: rebuilt when one of them changes, not
    // every frame.
    const StrandGrid grid = strand_grid(p);
    const std::array<float, 10> key{static_cast<float>(p.view.shells), c.sharpness, c.density, c.normal_tilt,
                                    static_cast<float>(c.pattern), c.thickness, c.taper, c.length_variation,
                                    c.strand_jitter, grid.reach};
    // A few kept: the coats of a look take turns layer by layer (renderer_coats.cpp).
    // The block is packed at once, so a table cleared later is not read.
    auto found = subpixel_.find(key);
    if (found == subpixel_.end()) {
        if (subpixel_.size() >= 2 * kMaxCoats) subpixel_.clear();
        found = subpixel_.emplace(key, subpixel_tables(p)).first;
    }
    v.subpixel = &found->second;
    blocks_.add_coat(prog.block(kCoatBlock), p, v);
}

void Renderer::use(const ShaderProgram& prog, size_t coat, const Look& p, double time) {
    glUseProgram(prog.id());
    blocks_.bind_coat(coat);
    upload_shader_params(prog, p);
    // The environment's (FURLAB_ENV programs only declare them).
    if (const GLint sh = prog.uniform("u_env_sh"); sh >= 0)
        glUniform3fv(sh, 9, &environment_sh_[0].x);
    if (const GLint env = prog.uniform("u_env_map"); env >= 0) glUniform1i(env, kEnvironmentUnit);
    if (const GLint shadow = prog.uniform("u_shadow_map"); shadow >= 0) glUniform1i(shadow, kShadowUnit);
    if (const GLint front = prog.uniform("u_opacity_front"); front >= 0) glUniform1i(front, kOpacityFrontUnit);
    if (const GLint opacity = prog.uniform("u_opacity_map"); opacity >= 0) glUniform1i(opacity, kOpacityUnit);
    // Seconds wrap every hour: float time loses the wind's sub-frame precision past that.
    glUniform1f(prog.uniform("u_time"), static_cast<float>(std::fmod(time, 3600.0)));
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

void Renderer::upload_shader_params(const ShaderProgram& prog, const Look& p) const {
    for (const ShaderParamDecl& d : shader_params_) {
        GLint loc = prog.uniform(d.name);
        if (loc < 0) continue;
        ShaderParamValue v = shader_param_value(d, p.shader_params);
        switch (d.kind) {
        case ShaderParamKind::Float: glUniform1f(loc, v.numbers[0]); break;
        case ShaderParamKind::Color: {  // sRGB in the panel, decoded for linear lighting
            const glm::vec3 c = shading_color(glm::vec3(v.numbers[0], v.numbers[1], v.numbers[2]), p);
            glUniform3f(loc, c.x, c.y, c.z);
            break;
        }
        case ShaderParamKind::Toggle: glUniform1i(loc, v.numbers[0] != 0.0f ? 1 : 0); break;
        }
    }
}

}  // namespace furlab
