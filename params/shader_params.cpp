// shader_params.cpp: the annotation parser (see header).
#include "params/shader_params.hpp"

#include <algorithm>
#include <charconv>
#include <regex>

namespace furlab {

namespace {

bool parse_float(std::string_view s, float& out) {
    const char* end = s.data() + s.size();
    auto [p, ec] = std::from_chars(s.data(), end, out);
    return ec == std::errc() && p == end;
}

bool parse_floats(std::string_view s, std::vector<float>& out) {
    out.clear();
    size_t pos = 0;
    while (true) {
        size_t comma = s.find(',', pos);
        float v;
        if (!parse_float(s.substr(pos, comma == std::string_view::npos ? comma : comma - pos), v)) return false;
        out.push_back(v);
        if (comma == std::string_view::npos) return true;
        pos = comma + 1;
    }
}

const char* type_for(ShaderParamKind k) {
    return k == ShaderParamKind::Float ? "float" : k == ShaderParamKind::Color ? "vec3" : "bool";
}

}  // namespace

std::string ShaderParamIssue::to_string() const {
    return file + ":" + std::to_string(line) + ": error: " + message;
}

std::vector<ShaderParamDecl> parse_shader_params(std::string_view text, const std::string& file,
                                                 std::vector<ShaderParamIssue>& issues) {
    // An annotation is "// @word ..." on a line; the line must declare one uniform.
    static const std::regex annotation(R"(//\s*@(\w*)(.*)$)");
    static const std::regex uniform(R"(^\s*uniform\s+(\w+)\s+(\w+)\s*;\s*//)");
    static const std::regex pair(R"re(\s*(\w+)\s*=\s*("([^"]*)"|[^\s"]+))re");
    std::vector<ShaderParamDecl> out;
    int line_no = 0;
    size_t pos = 0;
    while (pos <= text.size()) {
        size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string line(text.substr(pos, end - pos));
        pos = end + 1;
        ++line_no;
        std::smatch a;
        if (!std::regex_search(line, a, annotation)) continue;
        auto issue = [&](std::string msg) { issues.push_back({file, line_no, std::move(msg)}); };
        const std::string tag = a[1];
        ShaderParamDecl d;
        if (tag == "param") d.kind = ShaderParamKind::Float;
        else if (tag == "color") d.kind = ShaderParamKind::Color;
        else if (tag == "toggle") d.kind = ShaderParamKind::Toggle;
        else {
            issue("unknown annotation @" + tag + " (expected @param, @color or @toggle)");
            continue;
        }
        std::smatch u;
        if (!std::regex_search(line, u, uniform)) {
            issue("@" + tag + " must follow a declaration 'uniform " + type_for(d.kind) + " NAME;' on the same line");
            continue;
        }
        d.name = u[2];
        d.file = file;
        d.line = line_no;
        if (u[1] != type_for(d.kind)) {
            issue("@" + tag + " needs a " + type_for(d.kind) + " uniform; " + d.name + " is " + std::string(u[1]));
            continue;
        }
        d.label = d.name.rfind("u_", 0) == 0 ? d.name.substr(2) : d.name;
        d.default_value = d.kind == ShaderParamKind::Color ? std::vector<float>{1, 1, 1} : std::vector<float>{0};
        bool ok = true, has_default = false;
        std::string rest = a[2];
        // Everything after the tag must be key=value pairs.
        std::string leftover = std::regex_replace(rest, pair, "");
        if (leftover.find_first_not_of(" \t\r") != std::string::npos) {
            issue("@" + tag + " " + d.name + ": expected key=value pairs, could not read '" +
                  leftover.substr(leftover.find_first_not_of(" \t\r")) + "'");
            continue;
        }
        for (std::sregex_iterator it(rest.begin(), rest.end(), pair), last; it != last && ok; ++it) {
            const std::string key = (*it)[1];
            const std::string value = (*it)[3].matched ? (*it)[3].str() : (*it)[2].str();
            auto bad = [&](const std::string& expected) {
                issue("@" + tag + " " + d.name + ": " + key + "=" + value + ": expected " + expected);
                ok = false;
            };
            if (key == "label") {
                d.label = value;
            } else if (key == "min" && d.kind == ShaderParamKind::Float) {
                if (!parse_float(value, d.min)) bad("a number");
            } else if (key == "max" && d.kind == ShaderParamKind::Float) {
                if (!parse_float(value, d.max)) bad("a number");
            } else if (key == "default") {
                has_default = true;
                if (d.kind == ShaderParamKind::Toggle) {
                    if (value == "true") d.default_value = {1};
                    else if (value == "false") d.default_value = {0};
                    else bad("true or false");
                } else if (d.kind == ShaderParamKind::Color) {
                    std::vector<float> c;
                    if (!parse_floats(value, c) || c.size() != 3) bad("three numbers r,g,b");
                    else d.default_value = c;
                } else {
                    float v;
                    if (!parse_float(value, v)) bad("a number");
                    else d.default_value = {v};
                }
            } else {
                issue("@" + tag + " " + d.name + ": unknown key '" + key + "' (expected " +
                      (d.kind == ShaderParamKind::Float ? "min, max, default or label" : "default or label") + ")");
                ok = false;
            }
        }
        if (!ok) continue;
        if (d.kind == ShaderParamKind::Float) {
            if (!(d.min < d.max)) {
                issue("@param " + d.name + ": min must be below max");
                continue;
            }
            if (!has_default) d.default_value = {d.min};
            if (d.default_value[0] < d.min || d.default_value[0] > d.max) {
                issue("@param " + d.name + ": default is outside min..max");
                continue;
            }
        }
        if (std::any_of(out.begin(), out.end(), [&](const ShaderParamDecl& o) { return o.name == d.name; })) {
            issue("@" + tag + " " + d.name + ": declared twice in this file");
            continue;
        }
        out.push_back(std::move(d));
    }
    return out;
}

ShaderParamValue shader_param_value(const ShaderParamDecl& decl, const ShaderParamValues& values) {
    ShaderParamValue v{decl.default_value, decl.kind == ShaderParamKind::Toggle};
    auto it = values.find(decl.name);
    if (it == values.end() || it->second.numbers.size() != decl.default_value.size()) return v;
    v.numbers = it->second.numbers;
    if (decl.kind == ShaderParamKind::Float) v.numbers[0] = std::clamp(v.numbers[0], decl.min, decl.max);
    if (decl.kind == ShaderParamKind::Color)
        for (float& c : v.numbers) c = std::clamp(c, 0.0f, 1.0f);
    if (decl.kind == ShaderParamKind::Toggle) v.numbers[0] = v.numbers[0] != 0.0f ? 1.0f : 0.0f;
    return v;
}

}  // namespace furlab
