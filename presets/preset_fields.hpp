// preset_fields.hpp: internal to presets/: reading the settings of a preset document
// into a look, by JSON path: one value by its field's type and range (read_field), an
// object of look settings (/scene, /view, /motion; a version 1 file's /params) and the
// coat list (/coats). What a document is and its version are preset_read.cpp's.
#pragma once

#include "presets/preset.hpp"

#include <string>

namespace furlab::preset_detail {

using json = nlohmann::ordered_json;

// "null", "the string \"x\"", "the number 3", "an array", ...: for messages.
std::string describe(const json& v);

// Warnings kept in full; beyond them only a count, so a hostile preset with 100,000
// unknown keys costs neither time (no "did you mean" search) nor a screenful each.
constexpr size_t kMaxWarnings = 20;

// Adds the warning `make()` builds, or only counts it once the cap is reached.
template <class Make> void warn(PresetLoad& r, size_t& dropped, Make&& make) {
    if (r.warnings.size() < kMaxWarnings) r.warnings.push_back(make());
    else ++dropped;
}

// One value `v` (at JSON path `path`) into field `f` of `p`, with a warning when it is
// clamped and an error when it has the wrong type.
void read_field(const FieldInfo& f, const json& v, const std::string& path, Look& p, PresetLoad& r,
                size_t& dropped);

// The settings of the object at `path` ("/view", or a version 1 file's "/params", which
// takes every field: `any_scope`) into `p`; a key of another scope is a warning saying
// where it belongs. False (with the error in r) when `obj` is not an object.
bool read_settings(const json& obj, const std::string& path, Scope scope, bool any_scope, Look& p,
                   PresetLoad& r, size_t& dropped);

// /coats: 1 to kMaxCoats coat objects (name, visible, the coat settings) into `look`'s
// coats; a coat's missing settings are the defaults. False, with the error, when the
// list is not one.
bool read_coats(const json& coats, Look& look, PresetLoad& r, size_t& dropped);

}  // namespace furlab::preset_detail
