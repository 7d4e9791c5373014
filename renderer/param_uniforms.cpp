// param_uniforms.cpp: the table-driven uniform upload (see header).
#include "renderer/param_uniforms.hpp"

#include "params/field_visit.hpp"
#include "renderer/map_textures.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <string>

namespace furlab {

void upload_field_uniforms(const ShaderProgram& prog, const FurParams& p) {
    for (const FieldInfo& f : fields()) {
        if (!f.shades) continue;
        GLint loc = prog.uniform("u_" + std::string(f.key));
        if (loc < 0) continue;  // not used by this program
        visit_field(f, p, overloaded{
            [&](IntCRef k) { glUniform1i(loc, k.value); },
            [&](EnumCRef k) { glUniform1i(loc, k.value); },
            [&](FloatCRef k) { glUniform1f(loc, k.value); },
            [&](BoolCRef k) { glUniform1i(loc, k.value ? 1 : 0); },
            [&](ColorCRef k) { glUniform3fv(loc, 1, glm::value_ptr(k.value)); },
            [&](Vec3CRef k) { glUniform3fv(loc, 1, glm::value_ptr(k.value)); },
            // A map: its sampler reads the texture unit the renderer binds it to.
            [&](PathCRef) { glUniform1i(loc, map_texture_unit(f)); },
        });
    }
}

}  // namespace furlab
