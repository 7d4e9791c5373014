// preset.hpp: the furlab preset format (versioned JSON, see presets/README.md):
// loading that is forgiving where it can be (missing keys keep their defaults,
// unknown keys and out-of-range values are warnings) and strict where it must be
// (wrong types, wrong format or version, invalid JSON are errors naming the JSON path
// or line and column), and saving that never loses a file (atomic rename). A failed
// load changes nothing. No GL, no ImGui.
#pragma once

#include "params/fur_params.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace furlab {

// 2: the look's settings in /scene, /view and /motion, the coats' in /coats (1 holds
// one coat, every setting in /params; it still loads, as that one coat).
constexpr int kPresetVersion = 4;
// The document type migrations edit (key order kept as in the file).
using nlohmann_json_document = nlohmann::ordered_json;
constexpr size_t kPresetMaxBytes = 1024 * 1024;

struct Preset {
    std::string name;
    std::string description;
    Look params;
    // The shader folder it was made with, by name (live/shader_folders.hpp: "shipped",
    // or a folder of the artist's); empty: not recorded (a library look, an older file).
    std::string shaders;
};

// A model or map path of a preset, by field (preset_paths.cpp).
struct OutsidePath {
    std::string key;   // the setting: "model", "density_map", "coats.1.length_map", ...
    std::string path;  // as written (on save: as it will be written)
    std::string pointer;  // its JSON path: "/scene/model", "/coats/1/length_map" ("/params/model" in version 1)
};

struct PresetLoad {
    bool ok = false;
    Preset preset;                      // valid only when ok
    std::vector<std::string> warnings;  // "/params/shells: 300 is outside 1..256; clamped to 256"
    std::vector<std::string> errors;    // "/params/shells: expected an integer, got the string \"thirty\""
    // The files it reads from outside its folder (leaving_preset_paths), each also a
    // warning: the editor names them before it reads them.
    std::vector<OutsidePath> outside;
    int version = 0;  // the file's, as written (1 or kPresetVersion); 0 when it has none that loads
};

// Parses preset JSON. `base` gives the values of keys the preset leaves out.
PresetLoad parse_preset(const std::string& text, const Look& base = default_params());

// The loader with its version machinery exposed, for testing migrations: reads
// documents up to `current_version`, turning version v into v+1 with
// `migrations[v - 1]` until current. parse_preset() is this with this build's version
// and migrations.
using PresetMigration = void (*)(nlohmann_json_document& doc);
PresetLoad parse_preset_versioned(const std::string& text, const Look& base, int current_version,
                                  const std::vector<PresetMigration>& migrations);

// Reads and parses a file; messages are prefixed with "path: ".
PresetLoad load_preset_file(const std::string& path, const Look& base = default_params());

// The preset as JSON: keys in field-table order, two-space indentation, one key per
// line (colours and vectors on one line), so one changed parameter is a one-line diff.
std::string preset_to_json(const Preset& preset);

// Writes atomically: a temporary file in the same folder, flushed and synced, renamed
// over `path`. On failure the previous file is untouched and `error` says why.
// `fail_after_bytes` (tests only) makes the write fail after that many bytes.
bool save_preset_file(const std::string& path, const Preset& preset, std::string& error,
                      size_t fail_after_bytes = static_cast<size_t>(-1));

// Paths in a preset (the `model` mesh and the maps, preset_paths.cpp): load_preset_file resolves
// those the preset sets against `preset_file`'s folder; save_preset_file writes them
// relative to it when they lie inside it (else as they are).
void resolve_preset_paths(Look& p, const Look& base, const std::filesystem::path& preset_file);
Look relative_preset_paths(const Look& p, const std::filesystem::path& preset_file);
// The paths of `p` (model, maps) that relative_preset_paths cannot write relative to
// `preset_file`'s folder because they lie outside it, in field order: the editor says
// so when it saves ("model path kept absolute: fox.obj is outside the preset's folder").
std::vector<OutsidePath> outside_preset_paths(const Look& p, const std::filesystem::path& preset_file);
// On load, the same rule for the paths a preset sets (those not kept from `base`), as
// written, before they are resolved: an absolute path, or one that steps up out of the
// folder ("../x.png", "maps/../../x.png"). Such a file is still read (artists keep
// models elsewhere), but a preset from someone else could read the artist's own
// files through it, so every load warns (preset_read.cpp), in field order.
std::vector<OutsidePath> leaving_preset_paths(const Look& p, const Look& base, bool version_1 = false);
// Every model and map path of `p`, inside its folder or not, by setting and JSON path:
// what `preset check` makes sure exists and loads.
std::vector<OutsidePath> all_preset_paths(const Look& p);
// The warning for one of them, by JSON path, its path escaped for printing:
// `/scene/model: "../secret/cat.glb" lies outside the preset's folder (read anyway; ...)`.
std::string leaving_path_warning(const OutsidePath& o);
// What the editor's status line says before it reads them, in one line:
// `cat.json reads files outside its folder: model "../m/cat.glb", color_map "/c.png"`.
std::string leaving_paths_note(const std::string& what, const std::vector<OutsidePath>& paths);

// JSON Schema (2020-12) of the format, generated from the field table: what
// presets/preset.schema.json holds (a test keeps the two equal).
std::string preset_schema_json();

}  // namespace furlab
