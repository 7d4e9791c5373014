// preset_read.cpp: reading presets: the JSON checks (encoding, syntax, format and
// version), migrations, and each field and shader parameter read with its warnings
// and errors by JSON path. Writing is preset_write.cpp, the schema preset_schema.cpp.
#include "presets/preset.hpp"

#include "io/file_read.hpp"
#include "io/printable.hpp"
#include "params/coats.hpp"
#include "params/number_format.hpp"
#include "params/param_parse.hpp"
#include "presets/preset_document.hpp"
#include "presets/preset_fields.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace furlab {
namespace {

// ordered_json keeps the document's key order, so messages come in file order.
using json = nlohmann::ordered_json;
using P = Look;

using preset_detail::describe;
using preset_detail::pointer_key;
using preset_detail::read_coats;
using preset_detail::read_settings;
using preset_detail::warn;
using preset_detail::kMaxWarnings;

// A shader parameter's number as a float: a value a float cannot hold (beyond
// +-3.4e38) would become inf, which a preset cannot save. The bound is where rounding
// to nearest gives inf (2^128 - 2^103), not FLT_MAX itself: "3.4028235e+38", the
// shortest text of FLT_MAX that the writer saves, is a little above it.
bool fits_float(double v) {
    static const double limit = std::ldexp(1.0, 128) - std::ldexp(1.0, 103);
    return std::isfinite(v) && std::fabs(v) < limit;
}

// Migrations: entry v turns a version-v document into version v+1.
// 1 -> 2 rewrites nothing: a version 1 file keeps every setting in /params and is
// read as one coat from there (so its messages name its own paths, /params/length),
// where version 2 has /scene, /view, /motion and /coats.
void version_1_is_read_as_one_coat(nlohmann_json_document&) {}

// The object of a scope a migration writes into: `scope` of version 2 on, /params for
// a version 1 file (which keeps everything there), made if absent; nullptr when the
// document holds something else there (left to the reader's message about it).
nlohmann_json_document* settings_of(nlohmann_json_document& doc, const char* scope) {
    const bool v1 = doc.contains("version") && doc["version"] == 1;
    const char* key = v1 ? "params" : scope;
    if (!doc.contains(key)) doc[key] = nlohmann_json_document::object();
    return doc[key].is_object() ? &doc[key] : nullptr;
}

// 2 -> 3: version 3 lights a look in linear light, in the generated studio, and
// grades it through the filmic curve by default. A look saved before knew only the
// seed's lighting on the colours as shown, one light and no environment, so it says
// so where it says nothing: it loads as it looked.
// A version 1 file says it in /params, where it keeps everything. A document whose
// /params or /view is not an object is left to the reader's message about it.
void version_2_lit_as_displayed(nlohmann_json_document& doc) {
    nlohmann_json_document* view = settings_of(doc, "view");
    if (!view) return;
    if (!view->contains("lighting_space")) (*view)["lighting_space"] = "display";
    if (!view->contains("tonemap")) (*view)["tonemap"] = "none";
    if (nlohmann_json_document* scene = settings_of(doc, "scene"); scene && !scene->contains("environment"))
        (*scene)["environment"] = "none";
}

// 3 -> 4: version 4 opens on the studio with the key's shadows and the fur's own
// shadow on by default. A look saved before had neither (nor, by default, the
// studio): it says so where it says nothing, and loads as it looked.
void version_3_unshadowed(nlohmann_json_document& doc) {
    nlohmann_json_document* scene = settings_of(doc, "scene");
    if (!scene) return;
    if (!scene->contains("environment")) (*scene)["environment"] = "none";
    if (!scene->contains("shadows")) (*scene)["shadows"] = false;
    if (!scene->contains("self_shadow")) (*scene)["self_shadow"] = 0;
}

const std::vector<PresetMigration>& migrations() {
    static const std::vector<PresetMigration> list = {version_1_is_read_as_one_coat, version_2_lit_as_displayed,
                                                      version_3_unshadowed};
    return list;
}

}  // namespace

static PresetLoad parse_document(const std::string& text, const Look& base, int current_version,
                                 const std::vector<PresetMigration>& steps);

PresetLoad parse_preset(const std::string& text, const Look& base) {
    return parse_preset_versioned(text, base, kPresetVersion, migrations());
}

PresetLoad parse_preset_versioned(const std::string& text, const Look& base, int current_version,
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

static PresetLoad parse_document(const std::string& text, const Look& base, int current_version,
                                 const std::vector<PresetMigration>& steps) {
    PresetLoad r;
    r.preset.params = base;
    size_t dropped = 0;  // warnings beyond kMaxWarnings
    auto fail = [&](std::string msg) {
        if (dropped > 0) r.warnings.push_back("and " + std::to_string(dropped) + " more warnings");
        r.errors.push_back(std::move(msg));
        r.ok = false;
        r.preset.params = base;  // a failed load changes nothing
        return r;
    };
    // The same for an error a reader has already added.
    auto fail_with_last = [&] {
        std::string msg = std::move(r.errors.back());
        r.errors.pop_back();
        return fail(std::move(msg));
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
    std::vector<std::string> duplicates;
    size_t duplicate_count = 0;
    try {
        preset_detail::parse_document_text(body, doc, duplicates, kMaxWarnings, duplicate_count);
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
    for (const std::string& d : duplicates)
        warn(r, dropped, [&] { return d + ": duplicate key; the last value is used"; });
    dropped += duplicate_count - duplicates.size();
    if (!doc.is_object()) return fail("/: expected a preset object, got " + describe(doc));
    if (!doc.contains("format")) return fail("/format: missing; expected \"furlab-preset\"");
    if (doc["format"] != "furlab-preset")
        return fail("/format: expected \"furlab-preset\", got " + describe(doc["format"]));
    if (!doc.contains("version")) return fail("/version: missing; expected an integer");
    if (!doc["version"].is_number_integer() && !doc["version"].is_number_unsigned())
        return fail("/version: expected an integer, got " + describe(doc["version"]));
    // Beyond long long (18446744073709551615) is newer too, and said as written.
    if (doc["version"].is_number_unsigned() &&
        doc["version"].get<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
        return fail("/version: " + doc["version"].dump() + " is newer than this furlab reads (up to " +
                    std::to_string(current_version) + "); update furlab");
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

    for (const char* key : {"name", "description", "shaders"}) {
        if (!doc.contains(key)) continue;
        if (!doc[key].is_string()) return fail(std::string("/") + key + ": expected a string, got " + describe(doc[key]));
        const std::string value = doc[key].get<std::string>();
        (key[0] == 'n' ? r.preset.name : key[0] == 'd' ? r.preset.description : r.preset.shaders) = value;
    }
    // Version 1 holds every setting in /params (one coat); version 2 the look's in
    // /scene, /view and /motion and the coats' in /coats.
    const bool v1 = version == 1;
    r.version = static_cast<int>(version);
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        static const char* common[] = {"format", "version", "name", "description", "shaders", "shader_params"};
        static const char* v1_keys[] = {"params"};
        static const char* v2_keys[] = {"scene", "view", "motion", "coats"};
        bool ok = false;
        for (const char* k : common) ok |= it.key() == k;
        for (const char* k : v1_keys) ok |= v1 && it.key() == k;
        for (const char* k : v2_keys) ok |= !v1 && it.key() == k;
        if (!ok) warn(r, dropped, [&] { return "/" + pointer_key(it.key()) + ": unknown key; ignored"; });
    }
    if (v1) {
        // One coat: the stack `base` may have is replaced by the file's one coat.
        r.preset.params.coats.resize(1);
        if (doc.contains("params") && !read_settings(doc["params"], "/params", Scope::coat, true, r.preset.params, r, dropped))
            return fail_with_last();
    } else {
        for (Scope scope : {Scope::scene, Scope::view, Scope::motion}) {
            const std::string key = scope_name(scope);
            if (doc.contains(key) && !read_settings(doc[key], "/" + key, scope, false, r.preset.params, r, dropped))
                return fail_with_last();
        }
        if (doc.contains("coats") && !read_coats(doc["coats"], r.preset.params, r, dropped)) return fail_with_last();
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
            } else if (v.is_number() && !fits_float(v.get<double>())) {
                r.errors.push_back(path + ": " + v.dump() + " is beyond the range of a float (+-3.4e38)");
                continue;
            } else if (v.is_number()) {
                value.numbers = {v.get<float>()};
            } else if (v.is_array() && v.size() == 3 &&
                       std::all_of(v.begin(), v.end(), [](const json& c) { return c.is_number(); })) {
                bool fit = true;
                for (size_t c = 0; c < 3 && fit; ++c) {
                    if (fits_float(v[c].get<double>())) continue;
                    r.errors.push_back(path + "/" + std::to_string(c) + ": " + v[c].dump() +
                                       " is beyond the range of a float (+-3.4e38)");
                    fit = false;
                }
                if (!fit) continue;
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
    // Past the cap: a hostile preset must not hide the files it reads behind twenty
    // unknown keys. There are at most as many as path fields.
    if (r.errors.empty()) {
        r.outside = leaving_preset_paths(r.preset.params, base, v1);
        for (const OutsidePath& o : r.outside) r.warnings.push_back(leaving_path_warning(o));
    }
    if (dropped > 0) r.warnings.push_back("and " + std::to_string(dropped) + " more warnings");
    r.ok = r.errors.empty();
    if (!r.ok) r.preset.params = base;  // a failed load changes nothing
    return r;
}

PresetLoad load_preset_file(const std::string& path, const Look& base) {
    PresetLoad r;
    // The one reader: a FIFO or device is refused without waiting on it, a directory
    // is named as one, and more than kMaxPresetBytes is not read at all.
    std::string error;
    std::optional<std::string> text = read_file(path, kMaxPresetBytes, error);
    if (!text) {
        r.errors.push_back(error);
        r.preset.params = base;
        return r;
    }
    r = parse_preset(*text, base);
    if (r.ok) resolve_preset_paths(r.preset.params, base, path);
    // The file's name is escaped here, once, so every caller prints it safely.
    const std::string shown = printable(path);
    for (std::string& w : r.warnings) w = shown + ": " + w;
    for (std::string& e : r.errors) e = shown + ": " + e;
    return r;
}

}  // namespace furlab
