// param_uniforms.hpp: uploads every shading field of the table to a program as
// u_<key>, by a loop over the table: no per-parameter code anywhere.
#pragma once

#include "params/fur_params.hpp"
#include "renderer/shader_program.hpp"

namespace furlab {

// The program must be in use (glUseProgram). Fields the program does not use are skipped.
void upload_field_uniforms(const ShaderProgram& program, const FurParams& params);

}  // namespace furlab
