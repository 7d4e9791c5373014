// shader_validate.hpp: glslang validation of a shader folder, before GL sees it:
// `furlab shaders check` runs it over every feature variant, the editor over the
// variant in use before a hot reload. Diagnostics are file:line against the files
// the artist edits (through the include line map). No GL needed.
#pragma once

#include "renderer/shader_program.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace furlab {

// The #define blocks of the feature switches' combinations that the checks compile:
// every combination of the names of variant_define_names (params/fur_params.hpp)
// but FURLAB_RIG, FURLAB_ENV and FURLAB_SHADOWS with those off, and the same spread
// over their seven other combinations (each value of every other switch meets each).
std::vector<std::string> all_variant_defines();

// Validates every program of the program table (renderer/program_table.hpp) in `dir` with each of
// `variants` (for the programs that take the feature defines). True when all compile;
// each problem is appended to `diagnostics` once.
bool validate_shader_dir(const std::filesystem::path& dir, const std::vector<std::string>& variants,
                         std::vector<ShaderDiagnostic>& diagnostics);

}  // namespace furlab
