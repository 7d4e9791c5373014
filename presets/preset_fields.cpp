// preset_fields.cpp: reading a preset's settings by JSON path (see preset_fields.hpp).
#include "presets/preset_fields.hpp"
#include "presets/preset_document.hpp"

#include "params/coats.hpp"
#include "params/field_visit.hpp"
#include "params/number_format.hpp"
#include "params/param_parse.hpp"

#include <algorithm>
#include <cmath>

namespace furlab::preset_detail {
namespace {

std::string num(double v) { return format_number(v, NumberStyle::exact_double); }


}  // namespace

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

void read_field(const FieldInfo& f, const json& v, const std::string& path, Look& p, PresetLoad& r,
                size_t& dropped) {
    auto clamp_warn = [&](double value, double lo, double hi, double& out) {
        out = value;
        if (value < lo || value > hi) {
            out = std::min(std::max(value, lo), hi);
            warn(r, dropped, [&] {
                return path + ": " + num(value) + " is outside " + num(lo) + ".." + num(hi) + "; clamped to " +
                       num(out);
            });
        }
    };
    auto three = [&](glm::vec3& target, const char* what, bool direction) {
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
        if (direction && out == glm::vec3(0)) {
            r.errors.push_back(path + ": expected a direction, got the zero vector");
            return;
        }
        target = out;
    };
    visit_field(f, p, overloaded{
        [&](IntRef k) {
            bool integral = v.is_number_integer() || v.is_number_unsigned() ||
                            (v.is_number_float() && std::isfinite(v.get<double>()) &&
                             v.get<double>() == std::floor(v.get<double>()));
            if (!integral) {
                r.errors.push_back(path + ": expected an integer, got " + describe(v));
                return;
            }
            double out;
            clamp_warn(v.get<double>(), f.min, f.max, out);
            k.value = static_cast<int>(out);
        },
        [&](FloatRef k) {
            if (!v.is_number()) {
                r.errors.push_back(path + ": expected a number, got " + describe(v));
                return;
            }
            double out;
            clamp_warn(v.get<double>(), f.min, f.max, out);
            k.value = static_cast<float>(out);
        },
        [&](BoolRef k) {
            if (!v.is_boolean()) {
                r.errors.push_back(path + ": expected true or false, got " + describe(v));
                return;
            }
            k.value = v.get<bool>();
        },
        [&](EnumRef k) {
            if (v.is_string()) {
                for (size_t i = 0; i < k.options.size(); ++i)
                    if (k.options[i] == v.get<std::string>()) {
                        k.value = static_cast<int>(i);
                        return;
                    }
                // A path (`model`); load_preset_file resolves it against the preset's folder.
                if (f.path_member && !v.get<std::string>().empty()) {
                    apply_path(p, f, v.get<std::string>());
                    return;
                }
            }
            r.errors.push_back(path + ": expected " + expected_text(f) + ", got " + describe(v));
        },
        [&](ColorRef k) { three(k.value, "a colour [r, g, b]", false); },
        [&](Vec3Ref k) { three(k.value, f.angles ? "angles [yaw, pitch, roll]" : "a vector [x, y, z]", !f.angles && !f.may_be_zero); },
        [&](PathRef k) {
            // A map's path ("" for none); load_preset_file resolves it against the preset's folder.
            if (!v.is_string()) {
                r.errors.push_back(path + ": expected " + expected_text(f) + ", got " + describe(v));
                return;
            }
            k.value = v.get<std::string>();
        },
    });
}


bool read_settings(const json& obj, const std::string& path, Scope scope, bool any_scope, Look& p,
                   PresetLoad& r, size_t& dropped) {
    if (!obj.is_object()) {
        r.errors.push_back(path + ": expected an object, got " + describe(obj));
        return false;
    }
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        // A coat's name and visibility are not settings: read_coats reads them.
        if (scope == Scope::coat && !any_scope && (it.key() == "name" || it.key() == "visible")) continue;
        const std::string at = path + "/" + pointer_key(it.key());
        const FieldInfo* f = find_field(it.key());
        if (!f) {
            warn(r, dropped, [&] {
                std::string msg = at + ": unknown parameter";
                std::string_view near = nearest_key(it.key());
                if (!near.empty()) msg += " (did you mean \"" + std::string(near) + "\"?)";
                return msg + "; ignored";
            });
            continue;
        }
        if (!any_scope && f->scope != scope) {
            warn(r, dropped, [&] {
                return at + ": a setting of the " + scope_name(f->scope) + ", not of the " + scope_name(scope) +
                       " (it belongs in " + (f->scope == Scope::coat ? std::string("/coats/N") : json_pointer(*f, 0)) +
                       "); ignored";
            });
            continue;
        }
        read_field(*f, it.value(), at, p, r, dropped);
    }
    return true;
}

bool read_coats(const json& coats, Look& look, PresetLoad& r, size_t& dropped) {
    if (!coats.is_array()) {
        r.errors.push_back("/coats: expected a list of coats, got " + describe(coats));
        return false;
    }
    if (coats.empty() || coats.size() > static_cast<size_t>(kMaxCoats)) {
        r.errors.push_back("/coats: expected 1 to " + std::to_string(kMaxCoats) + " coats, got " +
                           std::to_string(coats.size()));
        return false;
    }
    std::vector<Coat> read;
    for (size_t i = 0; i < coats.size(); ++i) {
        const std::string at = "/coats/" + std::to_string(i);
        const json& c = coats[i];
        if (!c.is_object()) {
            r.errors.push_back(at + ": expected a coat (an object), got " + describe(c));
            return false;
        }
        // A coat's settings the file leaves out are the defaults, not another coat's
        // (read into a default one-coat look, whose coat is then the look's coat i).
        Look coat = default_params();
        coat.coats[0].name = "coat " + std::to_string(i + 1);
        // find(), not a copy of the rest: ordered_json looks keys up one by one.
        if (auto name = c.find("name"); name != c.end()) {
            if (!name->is_string()) r.errors.push_back(at + "/name: expected a string, got " + describe(*name));
            else coat.coats[0].name = name->get<std::string>();
        }
        if (auto visible = c.find("visible"); visible != c.end()) {
            if (!visible->is_boolean())
                r.errors.push_back(at + "/visible: expected true or false, got " + describe(*visible));
            else coat.coats[0].visible = visible->get<bool>();
        }
        read_settings(c, at, Scope::coat, false, coat, r, dropped);
        read.push_back(coat.coats[0]);
    }
    look.coats = std::move(read);
    return true;
}

}  // namespace furlab::preset_detail
