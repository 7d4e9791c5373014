// preset.cpp: preset parsing, validation, migration and saving (see header).
#include "presets/preset.hpp"

#include "io/atomic_file.hpp"
#include "params/param_parse.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace furlab {
namespace {

// ordered_json keeps the document's key order, so messages come in file order.
using json = nlohmann::ordered_json;
using P = FurParams;

std::string num(double v) {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

// The shortest text that reads back as the same float ("0.36", not 0.3600000143).
std::string float_text(float v) {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

std::string describe(const json& v) {
    switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    // replace: a string with invalid UTF-8 is described, not thrown about.
    case json::value_t::string: return "the string " + v.dump(-1, ' ', false, json::error_handler_t::replace);
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "the number " + v.dump();
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "something else";
    }
}

// JSON pointer escaping of a key (RFC 6901).
std::string pointer_key(const std::string& k) {
    std::string out;
    for (char c : k) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

// Migrations: entry v turns a version-v document into version v+1. Version 1 is the
// first format, so the list is empty; a v2 adds its step here.
const std::vector<PresetMigration>& migrations() {
    static const std::vector<PresetMigration> list = {};
    return list;
}

void read_field(const FieldInfo& f, const json& v, const std::string& path, P& p, PresetLoad& r) {
    auto clamp_warn = [&](double value, double lo, double hi, double& out) {
        out = value;
        if (value < lo || value > hi) {
            out = std::min(std::max(value, lo), hi);
            r.warnings.push_back(path + ": " + num(value) + " is outside " + num(lo) + ".." + num(hi) +
                                 "; clamped to " + num(out));
        }
    };
    switch (f.type) {
    case FieldType::Int: {
        bool integral = v.is_number_integer() || v.is_number_unsigned() ||
                        (v.is_number_float() && std::isfinite(v.get<double>()) &&
                         v.get<double>() == std::floor(v.get<double>()));
        if (!integral) {
            r.errors.push_back(path + ": expected an integer, got " + describe(v));
            return;
        }
        double out;
        clamp_warn(v.get<double>(), f.min, f.max, out);
        p.*std::get<int P::*>(f.member) = static_cast<int>(out);
        return;
    }
    case FieldType::Float: {
        if (!v.is_number()) {
            r.errors.push_back(path + ": expected a number, got " + describe(v));
            return;
        }
        double out;
        clamp_warn(v.get<double>(), f.min, f.max, out);
        p.*std::get<float P::*>(f.member) = static_cast<float>(out);
        return;
    }
    case FieldType::Bool:
        if (!v.is_boolean()) {
            r.errors.push_back(path + ": expected true or false, got " + describe(v));
            return;
        }
        p.*std::get<bool P::*>(f.member) = v.get<bool>();
        return;
    case FieldType::Enum: {
        if (v.is_string()) {
            for (size_t i = 0; i < f.options.size(); ++i)
                if (f.options[i] == v.get<std::string>()) {
                    p.*std::get<int P::*>(f.member) = static_cast<int>(i);
                    return;
                }
            // A path (`model`); load_preset_file resolves it against the preset's folder.
            if (f.path_member && !v.get<std::string>().empty()) {
                apply_path(p, f, v.get<std::string>());
                return;
            }
        }
        r.errors.push_back(path + ": expected " + expected_text(f) + ", got " + describe(v));
        return;
    }
    case FieldType::Color:
    case FieldType::Vec3: {
        const char* what = f.type == FieldType::Color ? "a colour [r, g, b]" : "a vector [x, y, z]";
        if (!v.is_array()) {
            r.errors.push_back(path + ": expected " + std::string(what) + ", got " + describe(v));
            return;
        }
        if (v.size() != 3) {
            r.errors.push_back(path + ": expected " + std::string(what) + " of 3 numbers, got " +
                               std::to_string(v.size()));
            return;
        }
        glm::vec3 out;
        for (size_t i = 0; i < 3; ++i) {
            if (!v[i].is_number()) {
                r.errors.push_back(path + "/" + std::to_string(i) + ": expected a number, got " + describe(v[i]));
                return;
            }
            double c;
            clamp_warn(v[i].get<double>(), f.min, f.max, c);
            out[static_cast<int>(i)] = static_cast<float>(c);
        }
        if (f.type == FieldType::Vec3 && out == glm::vec3(0)) {
            r.errors.push_back(path + ": expected a direction, got the zero vector");
            return;
        }
        p.*std::get<glm::vec3 P::*>(f.member) = out;
        return;
    }
    }
}

}  // namespace

static PresetLoad parse_document(const std::string& text, const FurParams& base, int current_version,
                                 const std::vector<PresetMigration>& steps);

PresetLoad parse_preset(const std::string& text, const FurParams& base) {
    return parse_preset_versioned(text, base, kPresetVersion, migrations());
}

PresetLoad parse_preset_versioned(const std::string& text, const FurParams& base, int current_version,
                                  const std::vector<PresetMigration>& steps) {
    // Whatever the input, a message and never an exception out of the loader.
    try {
        return parse_document(text, base, current_version, steps);
    } catch (const std::exception& e) {
        PresetLoad r;
        r.preset.params = base;
        r.errors.push_back(std::string("cannot read this preset: ") + e.what());
        return r;
    }
}

static PresetLoad parse_document(const std::string& text, const FurParams& base, int current_version,
                                 const std::vector<PresetMigration>& steps) {
    PresetLoad r;
    r.preset.params = base;
    auto fail = [&](std::string msg) {
        r.errors.push_back(std::move(msg));
        r.ok = false;
        return r;
    };
    if (text.empty()) return fail("empty file; expected a furlab preset (JSON)");
    if (text.size() > kPresetMaxBytes)
        return fail("file is " + std::to_string(text.size()) + " bytes; presets are at most 1 MiB");
    std::string_view body(text);
    // A UTF-8 byte order mark is harmless; other encodings are not JSON text here.
    if (body.substr(0, 3) == "\xEF\xBB\xBF") body.remove_prefix(3);
    if (body.size() >= 2 && ((body[0] == '\xFF' && body[1] == '\xFE') || (body[0] == '\xFE' && body[1] == '\xFF')))
        return fail("the file is UTF-16; save it as UTF-8");
    if (body.find('\0') != std::string_view::npos) return fail("binary data (NUL bytes); expected JSON text");

    json doc;
    try {
        doc = json::parse(body.begin(), body.end());
    } catch (const json::parse_error& e) {
        // Line and column of the byte where parsing stopped.
        size_t at = e.byte > 0 ? e.byte - 1 : 0, line = 1, col = 1;
        for (size_t i = 0; i < at && i < body.size(); ++i) {
            if (body[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        std::string what = e.what();
        // nlohmann's text: "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
        size_t colon = what.find(": ", what.find("parse error"));
        std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
        return fail("line " + std::to_string(line) + ", column " + std::to_string(col) + ": invalid JSON: " + detail);
    } catch (const json::exception& e) {
        // e.g. a number too large for a double: not JSON this loader can hold.
        std::string what = e.what();
        size_t bracket = what.find("] ");
        return fail("invalid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
    }
    if (!doc.is_object()) return fail("/: expected a preset object, got " + describe(doc));
    if (!doc.contains("format")) return fail("/format: missing; expected \"furlab-preset\"");
    if (doc["format"] != "furlab-preset")
        return fail("/format: expected \"furlab-preset\", got " + describe(doc["format"]));
    if (!doc.contains("version")) return fail("/version: missing; expected an integer");
    if (!doc["version"].is_number_integer() && !doc["version"].is_number_unsigned())
        return fail("/version: expected an integer, got " + describe(doc["version"]));
    const long long version = doc["version"].get<long long>();
    if (version > current_version)
        return fail("/version: " + std::to_string(version) + " is newer than this furlab reads (up to " +
                    std::to_string(current_version) + "); update furlab");
    if (version < 1) return fail("/version: expected 1 or later, got " + std::to_string(version));
    for (long long v = version; v < current_version; ++v) {
        if (static_cast<size_t>(v - 1) >= steps.size())
            return fail("/version: no migration from version " + std::to_string(v));
        steps[static_cast<size_t>(v - 1)](doc);
    }

    for (const char* key : {"name", "description"}) {
        if (!doc.contains(key)) continue;
        if (!doc[key].is_string()) return fail(std::string("/") + key + ": expected a string, got " + describe(doc[key]));
        (key[0] == 'n' ? r.preset.name : r.preset.description) = doc[key].get<std::string>();
    }
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        static const char* known[] = {"format", "version", "name", "description", "params", "shader_params"};
        bool ok = false;
        for (const char* k : known) ok |= it.key() == k;
        if (!ok) r.warnings.push_back("/" + pointer_key(it.key()) + ": unknown key; ignored");
    }
    if (doc.contains("params")) {
        const json& params = doc["params"];
        if (!params.is_object()) return fail("/params: expected an object, got " + describe(params));
        for (auto it = params.begin(); it != params.end(); ++it) {
            const std::string path = "/params/" + pointer_key(it.key());
            const FieldInfo* f = find_field(it.key());
            if (!f) {
                std::string msg = path + ": unknown parameter";
                std::string_view near = nearest_key(it.key());
                if (!near.empty()) msg += " (did you mean \"" + std::string(near) + "\"?)";
                r.warnings.push_back(msg + "; ignored");
                continue;
            }
            read_field(*f, it.value(), path, r.preset.params, r);
        }
    }
    if (doc.contains("shader_params")) {
        // The shaders' own parameters: kept whether or not a shader declares them now,
        // so a preset saved with another shader loses nothing.
        const json& sp = doc["shader_params"];
        if (!sp.is_object()) return fail("/shader_params: expected an object, got " + describe(sp));
        ShaderParamValues values;
        for (auto it = sp.begin(); it != sp.end(); ++it) {
            const std::string path = "/shader_params/" + pointer_key(it.key());
            const json& v = it.value();
            ShaderParamValue value;
            if (v.is_boolean()) {
                value = {{v.get<bool>() ? 1.0f : 0.0f}, true};
            } else if (v.is_number() && std::isfinite(v.get<double>())) {
                value.numbers = {v.get<float>()};
            } else if (v.is_array() && v.size() == 3 &&
                       std::all_of(v.begin(), v.end(), [](const json& c) { return c.is_number(); })) {
                for (const json& c : v) value.numbers.push_back(c.get<float>());
            } else {
                r.errors.push_back(path + ": expected a number, true or false, or three numbers r,g,b, got " +
                                   describe(v));
                continue;
            }
            values[it.key()] = value;
        }
        r.preset.params.shader_params = values;
    }
    r.ok = r.errors.empty();
    if (!r.ok) r.preset.params = base;  // a failed load changes nothing
    return r;
}

PresetLoad load_preset_file(const std::string& path, const FurParams& base) {
    PresetLoad r;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        r.errors.push_back(path + ": cannot open");
        r.preset.params = base;
        return r;
    }
    // Read at most one byte past the limit: a huge file is refused, not slurped.
    std::string text(kPresetMaxBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<size_t>(in.gcount()));
    r = parse_preset(text, base);
    if (r.ok) resolve_preset_paths(r.preset.params, base, path);
    for (std::string& w : r.warnings) w = path + ": " + w;
    for (std::string& e : r.errors) e = path + ": " + e;
    return r;
}

std::string preset_to_json(const Preset& preset) {
    std::ostringstream o;
    o << "{\n"
      << "  \"format\": \"furlab-preset\",\n"
      << "  \"version\": " << kPresetVersion << ",\n"
      << "  \"name\": " << json(preset.name).dump() << ",\n"
      << "  \"description\": " << json(preset.description).dump() << ",\n"
      << "  \"params\": {\n";
    const auto all = fields();
    for (size_t i = 0; i < all.size(); ++i) {
        const FieldInfo& f = all[i];
        o << "    \"" << f.key << "\": ";
        const P& p = preset.params;
        switch (f.type) {
        case FieldType::Int: o << p.*std::get<int P::*>(f.member); break;
        case FieldType::Float: o << float_text(p.*std::get<float P::*>(f.member)); break;
        case FieldType::Bool: o << ((p.*std::get<bool P::*>(f.member)) ? "true" : "false"); break;
        case FieldType::Enum: o << json(format_value(f, p)).dump(); break;
        case FieldType::Color:
        case FieldType::Vec3: {
            const glm::vec3& v = p.*std::get<glm::vec3 P::*>(f.member);
            o << "[" << float_text(v.x) << ", " << float_text(v.y) << ", " << float_text(v.z) << "]";
            break;
        }
        }
        o << (i + 1 < all.size() ? ",\n" : "\n");
    }
    o << "  }";
    const ShaderParamValues& sp = preset.params.shader_params;
    if (!sp.empty()) {
        o << ",\n  \"shader_params\": {\n";
        size_t i = 0;
        for (const auto& [name, v] : sp) {
            o << "    " << json(name).dump() << ": ";
            if (v.boolean) o << (!v.numbers.empty() && v.numbers[0] != 0.0f ? "true" : "false");
            else if (v.numbers.size() == 1) o << float_text(v.numbers[0]);
            else {
                o << "[";
                for (size_t c = 0; c < v.numbers.size(); ++c) o << (c ? ", " : "") << float_text(v.numbers[c]);
                o << "]";
            }
            o << (++i < sp.size() ? ",\n" : "\n");
        }
        o << "  }";
    }
    o << "\n}\n";
    return o.str();
}

std::string preset_schema_json() {
    json props = json::object();
    for (const FieldInfo& f : fields()) {
        json s{{"description", std::string(f.description)}};
        switch (f.type) {
        case FieldType::Int: s["type"] = "integer"; s["minimum"] = f.min; s["maximum"] = f.max; break;
        case FieldType::Float: s["type"] = "number"; s["minimum"] = f.min; s["maximum"] = f.max; break;
        case FieldType::Bool: s["type"] = "boolean"; break;
        case FieldType::Enum: {
            json options = json::array();
            for (auto o : f.options) options.push_back(std::string(o));
            if (f.path_member)  // or a mesh file's path, relative to the preset's folder
                s["anyOf"] = json::array({json{{"enum", options}}, json{{"type", "string"}, {"minLength", 1}}});
            else
                s["enum"] = options;
            break;
        }
        case FieldType::Color:
        case FieldType::Vec3:
            s["type"] = "array";
            s["items"] = json{{"type", "number"}, {"minimum", f.min}, {"maximum", f.max}};
            s["minItems"] = 3;
            s["maxItems"] = 3;
            break;
        }
        props[std::string(f.key)] = s;
    }
    json schema{
        {"$schema", "https://json-schema.org/draft/2020-12/schema"},
        {"$id", "https://furlab.invalid/preset.schema.json"},
        {"title", "furlab preset"},
        {"description", "A furlab look (generated from the field table by 'furlab preset schema')."},
        {"type", "object"},
        {"required", json::array({"format", "version"})},
        {"properties",
         {{"format", {{"const", "furlab-preset"}}},
          {"version", {{"type", "integer"}, {"minimum", 1}, {"maximum", kPresetVersion}}},
          {"name", {{"type", "string"}}},
          {"description", {{"type", "string"}}},
          {"params", {{"type", "object"}, {"properties", props}, {"additionalProperties", false}}},
          {"shader_params",
           {{"description", "Values of the shaders' own @param/@color/@toggle uniforms, by uniform name."},
            {"type", "object"},
            {"additionalProperties",
             {{"oneOf", json::array({json{{"type", "number"}}, json{{"type", "boolean"}},
                                     json{{"type", "array"}, {"items", {{"type", "number"}}},
                                          {"minItems", 3}, {"maxItems", 3}}})}}}}}}},
    };
    return schema.dump(2) + "\n";
}

bool save_preset_file(const std::string& path, const Preset& preset, std::string& error, size_t fail_after_bytes) {
    Preset relative = preset;
    relative.params = relative_preset_paths(preset.params, path);
    return write_file_atomically(path, preset_to_json(relative), error, fail_after_bytes);
}

}  // namespace furlab
