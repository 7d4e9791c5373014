// preset_write.cpp: writing presets: the preset as JSON text in field-table order
// and the atomic save. Reading is preset_read.cpp.
#include "presets/preset.hpp"

#include "io/atomic_file.hpp"
#include "io/file_read.hpp"
#include "params/coats.hpp"
#include "params/field_visit.hpp"
#include "params/number_format.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <vector>

namespace furlab {
namespace {

using json = nlohmann::ordered_json;
using P = Look;

// The shortest text that reads back as the same float ("0.36", not 0.3600000143).
// JSON has no inf or nan: like nlohmann's dump(), they are written as null, so the
// text stays JSON; save_preset_file refuses such a preset before writing it.
// Minus zero is written as 0: a reader takes "-0" as the integer 0 (nlohmann does), so
// its sign would not come back, and a second save would differ from the first (the
// preset fuzzer found "secondary_shift": -0.0).
std::string float_text(float v) {
    if (v == 0.0f) v = 0.0f;
    return std::isfinite(v) ? format_number(v, NumberStyle::exact_float) : "null";
}

// A string as JSON; replace: invalid UTF-8 becomes U+FFFD instead of an exception.
std::string string_text(const std::string& s) { return json(s).dump(-1, ' ', false, json::error_handler_t::replace); }

// The JSON path of the first value the text could not carry (a non-finite number),
// or empty when every value is finite.
std::string first_non_finite(const Preset& preset) {
    auto finite3 = [](const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
    for (int c = 0; c < coat_count(preset.params); ++c) {
        for (const FieldInfo& f : fields()) {
            if (c > 0 && f.scope != Scope::coat) continue;
            bool finite = visit_field(f, preset.params, c, overloaded{
                [](FloatCRef k) { return std::isfinite(k.value); },
                [&](ColorCRef k) { return finite3(k.value); },
                [&](Vec3CRef k) { return finite3(k.value); },
                [](auto) { return true; },  // ints, booleans and enums are always finite
            });
            if (!finite) return json_pointer(f, c);
        }
    }
    for (const auto& [name, v] : preset.params.shader_params)
        for (float x : v.numbers)
            if (!std::isfinite(x)) return "/shader_params/" + name;
    return {};
}

// The value of `f` in `p` as JSON text.
std::string value_text(const FieldInfo& f, const P& p) {
    auto vec = [](const glm::vec3& v) {
        return "[" + float_text(v.x) + ", " + float_text(v.y) + ", " + float_text(v.z) + "]";
    };
    return visit_field(f, p, overloaded{
        [](IntCRef k) { return std::to_string(k.value); },
        [](FloatCRef k) { return float_text(k.value); },
        [](BoolCRef k) { return std::string(k.value ? "true" : "false"); },
        [&](EnumCRef) { return json(format_value(f, p)).dump(); },
        [&](ColorCRef k) { return vec(k.value); },
        [&](Vec3CRef k) { return vec(k.value); },
        [](PathCRef k) { return string_text(k.value); },
    });
}

// The fields of `scope` of `p`, one per line at `indent`, with `lead` lines before them
// (a coat's name and visibility), comma-separated.
void write_settings(std::ostringstream& o, const P& p, Scope scope, const std::string& indent,
                    std::vector<std::string> lines) {
    for (const FieldInfo& f : fields())
        if (f.scope == scope) lines.push_back("\"" + std::string(f.key) + "\": " + value_text(f, p));
    for (size_t i = 0; i < lines.size(); ++i) o << indent << lines[i] << (i + 1 < lines.size() ? ",\n" : "\n");
}

}  // namespace

std::string preset_to_json(const Preset& preset) {
    std::ostringstream o;
    o << "{\n"
      << "  \"format\": \"furlab-preset\",\n"
      << "  \"version\": " << kPresetVersion << ",\n"
      << "  \"name\": " << string_text(preset.name) << ",\n"
      << "  \"description\": " << string_text(preset.description) << ",\n";
    if (!preset.shaders.empty()) o << "  \"shaders\": " << string_text(preset.shaders) << ",\n";
    // The look's settings by what they belong to, then the coats bottom up.
    for (Scope scope : {Scope::scene, Scope::view, Scope::motion}) {
        o << "  \"" << scope_name(scope) << "\": {\n";
        write_settings(o, preset.params, scope, "    ", {});
        o << "  },\n";
    }
    o << "  \"coats\": [\n";
    for (int c = 0; c < coat_count(preset.params); ++c) {
        const P coat = coat_params(preset.params, c);
        o << "    {\n";
        write_settings(o, coat, Scope::coat, "      ",
                       {"\"name\": " + string_text(coat.coats[0].name),
                        std::string("\"visible\": ") + (coat.coats[0].visible ? "true" : "false")});
        o << (c + 1 < coat_count(preset.params) ? "    },\n" : "    }\n");
    }
    o << "  ]";
    const ShaderParamValues& sp = preset.params.shader_params;
    if (!sp.empty()) {
        o << ",\n  \"shader_params\": {\n";
        size_t i = 0;
        for (const auto& [name, v] : sp) {
            o << "    " << string_text(name) << ": ";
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

bool save_preset_file(const std::string& path, const Preset& preset, std::string& error, size_t fail_after_bytes) {
    // Never write what would not load back.
    if (std::string at = first_non_finite(preset); !at.empty()) {
        error = path + ": not saved: " + at + " is not a finite number (JSON has no inf or nan)";
        return false;
    }
    Preset relative = preset;
    relative.params = relative_preset_paths(preset.params, path);
    std::string text = preset_to_json(relative);
    if (text.size() > kMaxPresetBytes) {
        error = path + ": not saved: the preset would be " + std::to_string(text.size()) +
                " bytes; presets are at most 1 MiB";
        return false;
    }
    return write_file_atomically(path, text, error, fail_after_bytes);
}

}  // namespace furlab
