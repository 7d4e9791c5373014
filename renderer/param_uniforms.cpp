// param_uniforms.cpp: the table-driven uniform upload (see header).
#include "renderer/param_uniforms.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <string>

namespace furlab {

void upload_field_uniforms(const ShaderProgram& prog, const FurParams& p) {
    for (const FieldInfo& f : fields()) {
        if (!f.shades) continue;
        GLint loc = prog.uniform("u_" + std::string(f.key));
        if (loc < 0) continue;  // not used by this program
        switch (f.type) {
        case FieldType::Int:
        case FieldType::Enum: glUniform1i(loc, p.*std::get<int FurParams::*>(f.member)); break;
        case FieldType::Float: glUniform1f(loc, p.*std::get<float FurParams::*>(f.member)); break;
        case FieldType::Bool: glUniform1i(loc, p.*std::get<bool FurParams::*>(f.member) ? 1 : 0); break;
        case FieldType::Color:
        case FieldType::Vec3: glUniform3fv(loc, 1, glm::value_ptr(p.*std::get<glm::vec3 FurParams::*>(f.member))); break;
        }
    }
}

}  // namespace furlab
