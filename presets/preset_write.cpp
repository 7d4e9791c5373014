// preset_write.cpp: writing presets: the preset as JSON text in field-table order
// and the atomic save. Reading is preset_read.cpp.
#include "presets/preset.hpp"

#include "io/atomic_file.hpp"
#include "params/field_visit.hpp"
#include "params/number_format.hpp"

#include <nlohmann/json.hpp>

#include <sstream>

namespace furlab {
namespace {

using json = nlohmann::ordered_json;
using P = FurParams;

// The shortest text that reads back as the same float ("0.36", not 0.3600000143).
std::string float_text(float v) { return format_number(v, NumberStyle::exact_float); }

}  // namespace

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
        auto vec = [](const glm::vec3& v) {
            return "[" + float_text(v.x) + ", " + float_text(v.y) + ", " + float_text(v.z) + "]";
        };
        o << visit_field(f, p, overloaded{
            [](IntCRef k) { return std::to_string(k.value); },
            [](FloatCRef k) { return float_text(k.value); },
            [](BoolCRef k) { return std::string(k.value ? "true" : "false"); },
            [&](EnumCRef) { return json(format_value(f, p)).dump(); },
            [&](ColorCRef k) { return vec(k.value); },
            [&](Vec3CRef k) { return vec(k.value); },
        });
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

bool save_preset_file(const std::string& path, const Preset& preset, std::string& error, size_t fail_after_bytes) {
    return write_file_atomically(path, preset_to_json(preset), error, fail_after_bytes);
}

}  // namespace furlab
