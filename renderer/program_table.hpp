// program_table.hpp: the one list of the renderer's GL programs: each program's
// name, its vertex and fragment file in the shader folder, whether it is compiled
// once per feature variant (with variant_defines, params/fur_params.hpp) and which
// vertex outputs it captures with transform feedback. The renderer's build and
// reload and the glslang validation (live/shader_validate.cpp) all iterate it, so a
// new program is one row here. Plain data: no GL calls, no file access.
#pragma once

#include "params/fur_params.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace furlab {

// Index of a program in the table (and in the renderer's program sets).
enum class ProgramId : size_t { shell, fin, background_polygon, blur, march, opacity, ground, skin, blur_backdrop };

struct ProgramInfo {
    ProgramId id;
    std::string_view name;  // what messages and tests call it
    std::string_view vert;  // file names in the shader folder
    std::string_view frag;
    bool variants;  // compiled with the feature #defines, once per variant in use
    std::span<const std::string_view> feedback = {};  // transform-feedback outputs
    // Built only into the variants of this `method` (params/fur_params.hpp); none: all.
    // The marched pass is not compiled for a shells-only session (a compile on
    // llvmpipe is a noticeable wait).
    std::optional<Method> method = std::nullopt;
    // More #defines, after the variant's: a second program from the same files.
    std::string_view defines = {};
    // Built only into the variants that shadow the fur with itself (FURLAB_SELF_SHADOW).
    bool self_shadow_only = false;
    // Shades a coat, so reads the coat block (a program without one is an old folder's).
    bool reads_coat = true;
};

// What the skinning pass captures: a posed Vertex and its root's drag (gpu_mesh.hpp's
// PosedVertex).
inline constexpr std::array<std::string_view, 5> kSkinFeedback{"o_position", "o_normal", "o_tangent", "o_uv",
                                                               "o_lag"};

inline constexpr std::array<ProgramInfo, 9> kProgramTable{{
    {ProgramId::shell, "shell", "shell.vert", "shell.frag", true},
    {ProgramId::fin, "fin", "fin.vert", "fin.frag", true},
    {ProgramId::background_polygon, "background_polygon", "background_polygon.vert", "background_polygon.frag", false},
    {ProgramId::blur, "blur", "post.vert", "blur.frag", false},
    {ProgramId::march, "march", "march.vert", "march.frag", true, {}, Method::march},
    // The shells seen from the key light, adding up the fur's opacity (renderer_opacity.cpp).
    {ProgramId::opacity, "opacity", "shell.vert", "shell.frag", true, {}, std::nullopt, "#define FURLAB_OPACITY_PASS 1\n",
     true},
    // The shadow-catching ground (renderer_ground.cpp): the frame block only.
    {ProgramId::ground, "ground", "ground.vert", "ground.frag", false, {}, std::nullopt, {}, false, false},
    // A skinned model posed once a frame by transform feedback (renderer_skin.cpp).
    {ProgramId::skin, "skin", "skin.vert", "skin.frag", false, kSkinFeedback, std::nullopt, {}, false, false},
    // The post pass with the environment as the backdrop (grade.glsl): its own program,
    // because llvmpipe runs a branch's body even where a uniform skips it (the backdrop's
    // ray and panorama read were 10 ms of the blur's 24 at 640x480).
    {ProgramId::blur_backdrop, "blur_backdrop", "post.vert", "blur.frag", false, {}, std::nullopt,
     "#define FURLAB_BACKDROP 1\n"},
}};

// The post pass's programs: no fur programs, they read no blocks.
constexpr bool is_post(ProgramId id) { return id == ProgramId::blur || id == ProgramId::blur_backdrop; }
inline constexpr size_t kProgramCount = kProgramTable.size();

constexpr size_t index_of(ProgramId id) { return static_cast<size_t>(id); }

// Whether a variant of `method` has the program.
constexpr bool in_method(const ProgramInfo& info, Method method) { return !info.method || *info.method == method; }
// Whether the variant of `look` has the program (its method, and self-shadowing).
inline bool in_variant(const ProgramInfo& info, const Look& look) {
    return in_method(info, look.view.method) && (!info.self_shadow_only || look.scene.self_shadow > 0);
}

// Rows are in ProgramId order: the renderer indexes its program sets by id.
static_assert([] {
    for (size_t i = 0; i < kProgramCount; ++i)
        if (index_of(kProgramTable[i].id) != i) return false;
    return true;
}());

}  // namespace furlab
