// param_parse.cpp: strict parsing of parameter values from text (see header).
#include "params/param_parse.hpp"

#include "params/coats.hpp"
#include "params/field_visit.hpp"
#include "params/number_format.hpp"

#include <charconv>
#include <cmath>

namespace furlab {
namespace {

using P = Look;

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

bool parse_double(std::string_view s, double& out) {
    s = trim(s);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return false;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    // Reject trailing junk ("1.4x") and non-finite values: neither is a setting.
    return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

bool parse_int(std::string_view s, long long& out) {
    s = trim(s);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return false;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size();
}

ParseResult fail(const FieldInfo& f, std::string_view value) {
    return {false, std::string(f.key) + ": expected " + expected_text(f) + ", got '" +
                       std::string(value) + "'"};
}

}  // namespace

std::string expected_text(const FieldInfo& f) {
    const std::string range = format_number(f.min) + ".." + format_number(f.max);
    // The const visit: only the kind matters here, not the value.
    return visit_field(f, default_params(), overloaded{
        [&](IntCRef) { return "an integer in " + range; },
        [&](FloatCRef) { return "a number in " + range; },
        [](BoolCRef) { return std::string("true or false"); },
        [&](EnumCRef k) {
            std::string s = "one of ";
            for (size_t i = 0; i < k.options.size(); ++i) s += (i ? "|" : "") + std::string(k.options[i]);
            if (f.path_member) s += f.key == "model" ? " or the path of a mesh file" : " or the path of a file";
            return s;
        },
        [&](ColorCRef) { return "three numbers r,g,b in " + range; },
        [&](Vec3CRef) {
            return (f.angles ? "three angles yaw,pitch,roll in degrees, in " : "three numbers x,y,z in ") + range;
        },
        [](PathCRef) { return std::string("the path of an image file (PNG or JPEG), or nothing for none"); },
    });
}

namespace {

// Three comma-separated numbers in the field's range.
bool parse_three(const FieldInfo& f, std::string_view v, double (&c)[3]) {
    std::string_view rest = v;
    for (int i = 0; i < 3; ++i) {
        size_t comma = rest.find(',');
        std::string_view part = i < 2 ? rest.substr(0, comma) : rest;
        if ((i < 2 && comma == std::string_view::npos) || !parse_double(part, c[i]) || c[i] < f.min ||
            c[i] > f.max)
            return false;
        if (i < 2) rest = rest.substr(comma + 1);
    }
    return true;
}

glm::vec3 to_vec3(const double (&c)[3]) {
    return glm::vec3(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
}

}  // namespace

ParseResult apply_value(Look& p, const FieldInfo& f, std::string_view value, int coat) {
    std::string_view v = trim(value);
    return visit_field(f, p, coat, overloaded{
        [&](IntRef k) {
            long long i = 0;
            if (!parse_int(v, i) || i < f.min || i > f.max) return fail(f, value);
            k.value = static_cast<int>(i);
            return ParseResult{};
        },
        [&](FloatRef k) {
            double d = 0;
            if (!parse_double(v, d) || d < f.min || d > f.max) return fail(f, value);
            k.value = static_cast<float>(d);
            return ParseResult{};
        },
        [&](BoolRef k) {
            if (v == "true" || v == "1" || v == "on" || v == "yes") k.value = true;
            else if (v == "false" || v == "0" || v == "off" || v == "no") k.value = false;
            else return fail(f, value);
            return ParseResult{};
        },
        [&](EnumRef k) {
            for (size_t i = 0; i < k.options.size(); ++i) {
                if (k.options[i] == v) {
                    k.value = static_cast<int>(i);
                    return ParseResult{};
                }
            }
            if (f.path_member && !v.empty()) return apply_path(p, f, v);
            return fail(f, value);
        },
        [&](ColorRef k) {
            double c[3];
            if (!parse_three(f, v, c)) return fail(f, value);
            k.value = to_vec3(c);
            return ParseResult{};
        },
        [&](Vec3Ref k) {
            double d[3];
            if (!parse_three(f, v, d)) return fail(f, value);
            // A zero direction has no meaning; the shaders would normalise it to NaN.
            if (!f.angles && !f.may_be_zero && d[0] == 0 && d[1] == 0 && d[2] == 0)
                return ParseResult{false, std::string(f.key) + ": expected a non-zero direction, got '" +
                                              std::string(value) + "'"};
            k.value = to_vec3(d);
            return ParseResult{};
        },
        [&](PathRef k) {
            // Any text is a path (checked when the map is loaded); empty is none.
            k.value = std::string(v);
            return ParseResult{};
        },
    });
}

ParseResult apply_path(Look& p, const FieldInfo& f, std::string_view path) {
    if (!f.path_member || f.type != FieldType::Enum || path.empty()) return fail(f, path);
    // The index past the options: "a file" (Model::file for `model`).
    visit_field(f, p, overloaded{[&](EnumRef k) { k.value = static_cast<int>(f.options.size()); }, [](auto) {}});
    p.scene.*f.path_member = std::string(path);
    return {};
}

ParseResult apply_assignment(Look& p, std::string_view assignment) {
    size_t eq = assignment.find('=');
    if (eq == std::string_view::npos)
        return {false, "--set '" + std::string(assignment) + "': expected key=value"};
    std::string_view key = trim(assignment.substr(0, eq));
    int coat = -1;
    std::string error;
    // A coat's name and visibility are not fields of the table: coats.N.name, coats.N.visible.
    std::string_view rest;
    if (!split_coat_path(p, key, coat, rest, error)) return {false, error};
    if (coat >= 0 && (rest == "name" || rest == "visible")) {
        Coat& holder = coat_holder(p, coat);
        const std::string_view v = trim(assignment.substr(eq + 1));
        if (rest == "name") {
            holder.name = std::string(v);
        } else if (v == "true" || v == "false") {
            holder.visible = v == "true";
        } else {
            return {false, std::string(key) + ": expected true or false, got '" + std::string(v) + "'"};
        }
        return {};
    }
    const FieldInfo* f = find_setting(p, key, coat, error);
    if (!f && !error.empty()) return {false, error};
    if (!f) {
        std::string msg = "unknown parameter '" + std::string(key) + "'";
        const std::string_view bare = key.substr(key.rfind('.') == std::string_view::npos ? 0 : key.rfind('.') + 1);
        std::string_view near = nearest_key(bare);
        if (!near.empty() && near != bare) msg += " (did you mean '" + std::string(near) + "'?)";
        msg += "; 'furlab params' lists them all";
        return {false, msg};
    }
    const std::string_view value = assignment.substr(eq + 1);
    if (coat >= 0) return apply_value(p, *f, value, coat);
    // A coat's setting without a coat: every coat's, all or none (the first failure
    // leaves the look as it was).
    Look out = p;
    for (int i = 0; i < (f->scope == Scope::coat ? coat_count(p) : 1); ++i)
        if (ParseResult r = apply_value(out, *f, value, i); !r.ok) return r;
    p = std::move(out);
    return {};
}

}  // namespace furlab
