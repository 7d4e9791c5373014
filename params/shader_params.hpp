// shader_params.hpp: parameters declared by the shaders themselves. A uniform with an
// annotation comment appears on the panel, is uploaded every frame and is saved in
// presets, with no C++ change:
//   uniform float u_curl;    // @param min=0 max=2 default=0.5 label="Curl"
//   uniform vec3 u_tint;     // @color default=1,0.8,0.6 label="Tint"
//   uniform bool u_sparkle;  // @toggle default=false
// This file parses the annotations (text only: no GL, no JSON) and holds the values;
// the renderer keeps the declarations whose uniform the compiled programs actually
// use. A malformed annotation is an issue with file and line, and that uniform is
// skipped; it never stops the others.
#pragma once

#include <compare>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace furlab {

enum class ShaderParamKind { Float, Color, Toggle };

struct ShaderParamDecl {
    std::string name;   // the uniform, e.g. "u_curl"
    std::string label;  // shown on the panel (default: the name without "u_")
    ShaderParamKind kind = ShaderParamKind::Float;
    float min = 0.0f, max = 1.0f;     // @param only
    std::vector<float> default_value;  // 1 number (toggle: 0 or 1) or 3 for a colour
    std::string file;
    int line = 0;
};

struct ShaderParamIssue {
    std::string file;
    int line = 0;
    std::string message;
    std::string to_string() const;  // "file:line: error: message"
};

// A value as presets keep it: numbers, and whether it is a JSON boolean. Values whose
// uniform is gone stay here (and in saved presets), so nothing is lost.
struct ShaderParamValue {
    std::vector<float> numbers;
    bool boolean = false;
    auto operator<=>(const ShaderParamValue&) const = default;
};
using ShaderParamValues = std::map<std::string, ShaderParamValue>;

// Every annotated uniform of one file's text.
std::vector<ShaderParamDecl> parse_shader_params(std::string_view text, const std::string& file,
                                                 std::vector<ShaderParamIssue>& issues);

// The value to use for `decl`: the stored one if it fits the declaration (clamped to
// the range), else the default.
ShaderParamValue shader_param_value(const ShaderParamDecl& decl, const ShaderParamValues& values);

}  // namespace furlab
