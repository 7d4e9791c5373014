// preset_library.hpp: where presets live and which ones there are: the library that
// ships with furlab (read-only: loading one never makes it the file that Save writes
// over), the user's own folder ($XDG_DATA_HOME/furlab/presets, by default
// ~/.local/share/furlab/presets), the listing of both that the editor shows, and the
// file name a new preset gets. Reading and writing one preset is preset.hpp's; this
// file knows nothing of ImGui (the panel in ui/ shows these entries).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace furlab {

struct PresetEntry {
    std::string name;  // shown: the preset's own name, or its file name without .json
    std::string path;  // loaded
    bool library = false;
    std::string description;  // the preset's own, empty when it has none (or does not load)
    std::string thumbnail;    // the picture beside it (its path with .png for .json), if there is one
};

// Where the thumbnail of the preset at `path` is, or would be written: the same path
// with .png for .json.
std::filesystem::path thumbnail_path(const std::filesystem::path& path);

// The library folder: the source tree's presets/library when it exists (a build run
// in place), else the installed one; empty when neither exists.
std::filesystem::path library_preset_dir();

// The user's folder, from XDG_DATA_HOME or HOME (empty when neither is set). Not
// created here: Save As creates it when it first writes.
std::filesystem::path user_preset_dir();

// Whether `path` (relative to the working directory, or absolute) names a file in
// `library` (or in a folder below it). Compared as whole path components after
// resolving ".", ".." and symbolic links where the files exist, so "library-old/x"
// is not in "library". An empty `library` holds nothing.
bool is_library_preset(const std::filesystem::path& path, const std::filesystem::path& library);
bool is_library_preset(const std::filesystem::path& path);  // in library_preset_dir()

// The .json files of `library` then of `user`, each folder sorted by file name; a
// missing folder lists nothing. A file that does not load is still listed (loading
// it then says why). Each entry's description and thumbnail are filled in.
std::vector<PresetEntry> scan_presets(const std::filesystem::path& library, const std::filesystem::path& user);
std::vector<PresetEntry> scan_presets();  // library_preset_dir() and user_preset_dir()

// A file name (without .json) for a preset name: lower-case letters, digits and
// single dashes; "preset" when nothing of the name is left.
std::string slug(const std::string& name);

}  // namespace furlab
