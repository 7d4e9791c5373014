// param_parse.cpp: strict parsing of parameter values from text (see header).
#include "params/param_parse.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace furlab {
namespace {

using P = FurParams;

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

std::string num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

ParseResult fail(const FieldInfo& f, std::string_view value) {
    return {false, std::string(f.key) + ": expected " + expected_text(f) + ", got '" +
                       std::string(value) + "'"};
}

}  // namespace

std::string expected_text(const FieldInfo& f) {
    switch (f.type) {
    case FieldType::Int: return "an integer in " + num(f.min) + ".." + num(f.max);
    case FieldType::Float: return "a number in " + num(f.min) + ".." + num(f.max);
    case FieldType::Bool: return "true or false";
    case FieldType::Enum: {
        std::string s = "one of ";
        for (size_t i = 0; i < f.options.size(); ++i) s += (i ? "|" : "") + std::string(f.options[i]);
        if (f.path_member) s += " or the path of a mesh file";
        return s;
    }
    case FieldType::Color: return "three numbers r,g,b in " + num(f.min) + ".." + num(f.max);
    case FieldType::Vec3: return "three numbers x,y,z in " + num(f.min) + ".." + num(f.max);
    }
    return {};
}

ParseResult apply_value(FurParams& p, const FieldInfo& f, std::string_view value) {
    std::string_view v = trim(value);
    switch (f.type) {
    case FieldType::Int: {
        long long i = 0;
        if (!parse_int(v, i) || i < f.min || i > f.max) return fail(f, value);
        p.*std::get<int P::*>(f.member) = static_cast<int>(i);
        return {};
    }
    case FieldType::Float: {
        double d = 0;
        if (!parse_double(v, d) || d < f.min || d > f.max) return fail(f, value);
        p.*std::get<float P::*>(f.member) = static_cast<float>(d);
        return {};
    }
    case FieldType::Bool: {
        bool b;
        if (v == "true" || v == "1" || v == "on" || v == "yes") b = true;
        else if (v == "false" || v == "0" || v == "off" || v == "no") b = false;
        else return fail(f, value);
        p.*std::get<bool P::*>(f.member) = b;
        return {};
    }
    case FieldType::Enum: {
        for (size_t i = 0; i < f.options.size(); ++i) {
            if (f.options[i] == v) {
                p.*std::get<int P::*>(f.member) = static_cast<int>(i);
                return {};
            }
        }
        if (f.path_member && !v.empty()) return apply_path(p, f, v);
        return fail(f, value);
    }
    case FieldType::Color:
    case FieldType::Vec3: {
        double c[3];
        std::string_view rest = v;
        for (int i = 0; i < 3; ++i) {
            size_t comma = rest.find(',');
            std::string_view part = i < 2 ? rest.substr(0, comma) : rest;
            if ((i < 2 && comma == std::string_view::npos) || !parse_double(part, c[i]) ||
                c[i] < f.min || c[i] > f.max)
                return fail(f, value);
            if (i < 2) rest = rest.substr(comma + 1);
        }
        // A zero direction has no meaning; the shaders would normalise it to NaN.
        if (f.type == FieldType::Vec3 && c[0] == 0 && c[1] == 0 && c[2] == 0)
            return {false, std::string(f.key) + ": expected a non-zero direction, got '" +
                               std::string(value) + "'"};
        p.*std::get<glm::vec3 P::*>(f.member) =
            glm::vec3(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
        return {};
    }
    }
    return fail(f, value);
}

ParseResult apply_path(FurParams& p, const FieldInfo& f, std::string_view path) {
    if (!f.path_member || path.empty()) return fail(f, path);
    p.*std::get<int P::*>(f.member) = static_cast<int>(f.options.size());
    p.*f.path_member = std::string(path);
    return {};
}

ParseResult apply_assignment(FurParams& p, std::string_view assignment) {
    size_t eq = assignment.find('=');
    if (eq == std::string_view::npos)
        return {false, "--set '" + std::string(assignment) + "': expected key=value"};
    std::string_view key = trim(assignment.substr(0, eq));
    const FieldInfo* f = find_field(key);
    if (!f) {
        std::string msg = "unknown parameter '" + std::string(key) + "'";
        std::string_view near = nearest_key(key);
        if (!near.empty()) msg += " (did you mean '" + std::string(near) + "'?)";
        msg += "; 'furlab params' lists them all";
        return {false, msg};
    }
    return apply_value(p, *f, assignment.substr(eq + 1));
}

}  // namespace furlab
