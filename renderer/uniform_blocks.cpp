// uniform_blocks.cpp: reading a block's layout from the driver, packing the frame
// and coat blocks by member name, and their buffers (see header).
#include "renderer/uniform_blocks.hpp"

#include "geometry/coverage.hpp"
#include "params/color_space.hpp"
#include "params/field_visit.hpp"
#include "params/strand_grid.hpp"
#include "renderer/map_textures.hpp"
#include "renderer/shader_program.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstring>
#include <optional>
#include <variant>

namespace furlab {
namespace {

// A value furlab writes into a block member of the matching GL type.
using Value = std::variant<int, float, glm::vec2, glm::vec3, glm::mat4, glm::vec4, std::span<const float>>;

GLint gl_type_of(const Value& v) {
    switch (v.index()) {
    case 0: return GL_INT;
    case 1: return GL_FLOAT;
    case 2: return GL_FLOAT_VEC2;
    case 3: return GL_FLOAT_VEC3;
    case 4: return GL_FLOAT_MAT4;
    case 5: return GL_FLOAT_VEC4;
    default: return GL_FLOAT;  // an array of floats
    }
}

const char* gl_type_name(GLint type) {
    switch (type) {
    case GL_INT: return "int";
    case GL_BOOL: return "bool";
    case GL_FLOAT: return "float";
    case GL_FLOAT_VEC2: return "vec2";
    case GL_FLOAT_VEC3: return "vec3";
    case GL_FLOAT_MAT4: return "mat4";
    case GL_FLOAT_VEC4: return "vec4";
    default: return "another type";
    }
}

// A shading field's value as written to its member u_<key>, when the member names one.
std::optional<Value> field_value(std::string_view member, const Look& p, const FieldInfo** field) {
    if (!member.starts_with("u_")) return std::nullopt;
    const FieldInfo* f = find_field(member.substr(2));
    if (!f || !f->shades || f->type == FieldType::Path) return std::nullopt;
    *field = f;
    return visit_field(*f, p, overloaded{
        [](IntCRef k) -> Value { return k.value; },
        [](EnumCRef k) -> Value { return k.value; },
        [](FloatCRef k) -> Value { return k.value; },
        [](BoolCRef k) -> Value { return k.value ? 1 : 0; },
        // The panel's colours are sRGB; linear lighting takes them decoded.
        [&](ColorCRef k) -> Value { return shading_color(k.value, p); },
        [](Vec3CRef k) -> Value { return k.value; },
        [](PathCRef) -> Value { return 0; },
    });
}

void write(std::vector<std::byte>& out, const BlockMember& m, const Value& v) {
    auto put = [&](GLint offset, const void* data, size_t n) {
        if (offset < 0 || static_cast<size_t>(offset) + n > out.size()) return;
        std::memcpy(out.data() + offset, data, n);
    };
    std::visit(overloaded{
        [&](int i) { put(m.offset, &i, sizeof i); },
        [&](float f) { put(m.offset, &f, sizeof f); },
        [&](const glm::vec2& v2) { put(m.offset, glm::value_ptr(v2), sizeof v2); },
        [&](const glm::vec3& v3) { put(m.offset, glm::value_ptr(v3), sizeof v3); },
        [&](const glm::vec4& v4) { put(m.offset, glm::value_ptr(v4), sizeof v4); },
        [&](const glm::mat4& mat) {  // column-major, std140's default
            for (int c = 0; c < 4; ++c) put(m.offset + c * m.matrix_stride, glm::value_ptr(mat[c]), 4 * sizeof(float));
        },
        [&](std::span<const float> a) {
            const size_t n = std::min(a.size(), static_cast<size_t>(m.count));
            for (size_t i = 0; i < n; ++i) put(m.offset + static_cast<GLint>(i) * m.array_stride, &a[i], sizeof(float));
        },
    }, v);
}

struct Named {
    std::string_view name;
    Value value;
};

// The derived members of each block: every name a block may hold besides u_<key>.
std::vector<Named> frame_values(const Look& p, const FrameValues& v) {
    // Each light of the rig as the light it adds: its colour in the shading space times
    // its intensity.
    const Scene& s = p.scene;
    return {{"u_view_proj", v.view_proj}, {"u_model_matrix", v.model_matrix}, {"u_eye_pos", v.eye},
            {"u_lag_center", v.lag_center}, {"u_noise_cells", v.noise_cells}, {"u_shadow_matrix", v.shadow_matrix},
            {"u_opacity_bounds", v.opacity_bounds},
            {"u_key_light", shading_color(s.key_color, p) * s.key_intensity},
            {"u_fill_light", shading_color(s.fill_color, p) * s.fill_intensity},
            {"u_rim_light", shading_color(s.rim_color, p) * s.rim_intensity}};
}

std::vector<Named> coat_values(const Look& p, const CoatValues& v) {
    const StrandGrid grid = strand_grid(p);
    std::span<const float> alpha, mean;
    float spread = 1.0f;
    if (v.subpixel) {
        alpha = v.subpixel->layer_alpha;
        mean = v.subpixel->layer_mean;
        spread = v.subpixel->tilt_spread;
    }
    // The s term's frequency, rounded so the pattern closes where s wraps (fur.glsl).
    return {{"u_frequency_s", wrapped_s_frequency(p.coats[0].frequency)},
            {"u_strand_cells", glm::vec2(grid.cells_s, grid.cells_t)},
            {"u_strand_reach", grid.reach},
            {"u_lag_rotation", v.lag_rotation},
            {"u_lag_offset", v.lag_offset},
            {"u_skin_lag", v.skin_lag},
            {"u_subpixel_alpha", alpha},
            {"u_subpixel_mean", mean},
            {"u_tilt_spread", spread}};
}

std::vector<std::byte> pack(const char* block, const BlockLayout& layout, const Look& p,
                            const std::vector<Named>& derived, bool coat, std::vector<std::string>* problems) {
    std::vector<std::byte> out(static_cast<size_t>(std::max(layout.size, 0)));
    auto problem = [&](const BlockMember& m, const std::string& what) {
        if (problems) problems->push_back(std::string(block) + " member " + m.name + ": " + what);
    };
    for (const BlockMember& m : layout.members) {
        std::optional<Value> v;
        const FieldInfo* field = nullptr;
        if (auto it = std::find_if(derived.begin(), derived.end(), [&](const Named& n) { return n.name == m.name; });
            it != derived.end())
            v = it->value;
        else if ((v = field_value(m.name, p, &field)) && !coat && field->scope == Scope::coat) {
            problem(m, "a coat's setting: declare it in " + std::string(kCoatBlock));
            continue;
        }
        if (!v) {
            problem(m, "furlab writes no value of this name into this block (a setting is u_<key>, see "
                       "`furlab params`)");
            continue;
        }
        const GLint want = gl_type_of(*v);
        const bool array = std::holds_alternative<std::span<const float>>(*v);
        const bool fits = m.type == want || (want == GL_INT && m.type == GL_BOOL);
        if (!fits || (array != (m.count > 1 || m.array_stride > 0))) {
            problem(m, std::string("declared as ") + gl_type_name(m.type) + (m.count > 1 ? " array" : "") +
                           ", furlab writes " + gl_type_name(want) + (array ? " array" : ""));
            continue;
        }
        write(out, m, *v);
    }
    return out;
}

}  // namespace

std::vector<std::byte> pack_frame_block(const BlockLayout& layout, const Look& p, const FrameValues& values,
                                        std::vector<std::string>* problems) {
    return pack(kFrameBlock, layout, p, frame_values(p, values), false, problems);
}

std::vector<std::byte> pack_coat_block(const BlockLayout& layout, const Look& coat, const CoatValues& values,
                                       std::vector<std::string>* problems) {
    return pack(kCoatBlock, layout, coat, coat_values(coat, values), true, problems);
}

std::vector<std::string> block_problems(const BlockLayout& frame, const BlockLayout& coat,
                                        const std::vector<std::string>& plain_uniforms, bool needs_coat) {
    std::vector<std::string> problems;
    const Look defaults;
    pack_frame_block(frame, defaults, {}, &problems);
    pack_coat_block(coat, defaults, {}, &problems);
    if (!coat && needs_coat)
        problems.push_back(std::string("reads no ") + kCoatBlock +
                           " block: the coat's settings reach the shaders only through the blocks of blocks.glsl "
                           "(a shader folder copied before furlab had them needs that file, included where the "
                           "settings are read)");
    // A setting declared as a plain uniform (as before the blocks) is never set.
    for (const std::string& name : plain_uniforms) {
        const FieldInfo* f = name.starts_with("u_") ? find_field(std::string_view(name).substr(2)) : nullptr;
        if (f && f->shades && f->type != FieldType::Path)
            problems.push_back("uniform " + name + " is a setting: declare it in a block of blocks.glsl "
                               "(as a plain uniform furlab never sets it)");
    }
    return problems;
}

std::vector<std::string> block_problems(const ShaderProgram& program, bool needs_coat) {
    std::vector<std::string> plain;
    GLint count = 0;
    glGetProgramiv(program.id(), GL_ACTIVE_UNIFORMS, &count);
    for (GLuint i = 0; i < static_cast<GLuint>(count); ++i) {
        GLint block = -1;
        glGetActiveUniformsiv(program.id(), 1, &i, GL_UNIFORM_BLOCK_INDEX, &block);
        if (block >= 0) continue;
        char buf[256] = {};
        GLsizei len = 0;
        glGetActiveUniformName(program.id(), i, sizeof buf, &len, buf);
        plain.emplace_back(buf, static_cast<size_t>(len));
    }
    return block_problems(program.block(kFrameBlock), program.block(kCoatBlock), plain, needs_coat);
}

void prepare_program(const ShaderProgram& program) {
    const GLuint id = program.id();
    if (const GLuint i = glGetUniformBlockIndex(id, kFrameBlock); i != GL_INVALID_INDEX)
        glUniformBlockBinding(id, i, kFrameBinding);
    if (const GLuint i = glGetUniformBlockIndex(id, kCoatBlock); i != GL_INVALID_INDEX)
        glUniformBlockBinding(id, i, kCoatBinding);
    glUseProgram(id);
    // A map field's sampler u_<key> reads its unit (white when the look names none).
    for (const FieldInfo& f : fields())
        if (f.type == FieldType::Path && f.shades)
            if (const GLint loc = program.uniform("u_" + std::string(f.key)); loc >= 0)
                glUniform1i(loc, map_texture_unit(f));
    if (const GLint loc = program.uniform("u_noise_texture"); loc >= 0) glUniform1i(loc, kNoiseUnit);
    if (const GLint loc = program.uniform("u_base_depth"); loc >= 0) glUniform1i(loc, kBaseDepthUnit);
    glUseProgram(0);
}

void UniformBlocks::upload_frame(const BlockLayout& layout, const Look& look, const FrameValues& values) {
    if (!frame_) frame_ = gl::make_buffer();
    const std::vector<std::byte> bytes = pack_frame_block(layout, look, values);
    glBindBuffer(GL_UNIFORM_BUFFER, frame_.get());
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(bytes.size(), 16)),
                 bytes.empty() ? nullptr : bytes.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBinding, frame_.get());
}

void UniformBlocks::add_coat(const BlockLayout& layout, const Look& coat, const CoatValues& values) {
    if (align_ == 0) {
        GLint align = 256;
        glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &align);
        align_ = static_cast<size_t>(std::max(align, 1));
    }
    const std::vector<std::byte> bytes = pack_coat_block(layout, coat, values);
    // Each coat block starts at a multiple of the driver's alignment (a range bound
    // must), right after the one before.
    const size_t at = (staged_.size() + align_ - 1) / align_ * align_;
    staged_.resize(at + std::max<size_t>(bytes.size(), 16));
    std::copy(bytes.begin(), bytes.end(), staged_.begin() + static_cast<std::ptrdiff_t>(at));
    ranges_.push_back({at, std::max<size_t>(bytes.size(), 16)});
}

void UniformBlocks::upload_coats() {
    if (!coats_) coats_ = gl::make_buffer();
    glBindBuffer(GL_UNIFORM_BUFFER, coats_.get());
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(staged_.size(), 16)),
                 staged_.empty() ? nullptr : staged_.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    bind_coat(0);
}

void UniformBlocks::bind_coat(size_t index) const {
    if (index >= ranges_.size()) return;
    glBindBufferRange(GL_UNIFORM_BUFFER, kCoatBinding, coats_.get(), static_cast<GLintptr>(ranges_[index].first),
                      static_cast<GLsizeiptr>(ranges_[index].second));
}

}  // namespace furlab
