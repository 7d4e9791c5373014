// preset_paths.cpp: file paths in presets (the `model` mesh, the maps): read relative to the
// preset file's folder, written relative to it when the file lies inside it, so a
// folder holding a preset and its model can move as a whole. On the command line
// paths stay relative to the working directory; this file is only about presets.
// It decides which paths lie outside the folder (to warn about them on load, to say
// so on save); whether a file may be read at all is not decided here: it is read.
#include "presets/preset.hpp"

#include "io/printable.hpp"

#include <optional>

namespace furlab {

namespace fs = std::filesystem;

void resolve_preset_paths(FurParams& p, const FurParams& base, const fs::path& preset_file) {
    for (const FieldInfo& f : fields()) {
        std::string* path = file_path_of(f, p);
        if (!path) continue;
        std::string& v = *path;
        // A path the preset left out (kept from `base`) is not the preset's to resolve.
        const std::string* kept = file_path_of(f, base);
        if ((kept && v == *kept) || fs::path(v).is_absolute()) continue;
        v = (preset_file.parent_path() / v).lexically_normal().string();
    }
}

namespace {
// `v` relative to `folder` when it lies inside it (no step up); nullopt when outside.
std::optional<std::string> inside(const std::string& v, const fs::path& folder) {
    const fs::path rel = fs::absolute(v).lexically_normal().lexically_relative(folder);
    if (rel.empty() || *rel.begin() == "..") return std::nullopt;
    return rel.string();
}
fs::path folder_of(const fs::path& preset_file) { return fs::absolute(preset_file).parent_path().lexically_normal(); }
}  // namespace

FurParams relative_preset_paths(const FurParams& p, const fs::path& preset_file) {
    FurParams out = p;
    const fs::path folder = folder_of(preset_file);
    for (const FieldInfo& f : fields()) {
        std::string* path = file_path_of(f, out);
        if (!path) continue;
        // Inside the folder: no step up. Outside: kept as it is (absolute or as given).
        if (std::optional<std::string> rel = inside(*path, folder)) *path = *rel;
    }
    return out;
}

std::vector<OutsidePath> outside_preset_paths(const FurParams& p, const fs::path& preset_file) {
    std::vector<OutsidePath> out;
    const fs::path folder = folder_of(preset_file);
    for (const FieldInfo& f : fields())
        if (const std::string* path = file_path_of(f, p); path && !inside(*path, folder))
            out.push_back({std::string(f.key), *path});
    return out;
}

std::vector<OutsidePath> leaving_preset_paths(const FurParams& p, const FurParams& base) {
    std::vector<OutsidePath> out;
    for (const FieldInfo& f : fields()) {
        const std::string* path = file_path_of(f, p);
        if (!path) continue;
        // As resolve_preset_paths: a path kept from `base` is not the preset's.
        const std::string* kept = file_path_of(f, base);
        if (kept && *path == *kept) continue;
        // Lexical, as the folder's own rule on save: "maps/../../x" is "../x". A
        // symlink inside the folder that points out is not seen; it is the artist's.
        const fs::path written(*path);
        const fs::path normal = written.lexically_normal();
        if (written.is_absolute() || (!normal.empty() && *normal.begin() == ".."))
            out.push_back({std::string(f.key), *path});
    }
    return out;
}

std::string leaving_path_warning(const OutsidePath& o) {
    return "/params/" + o.key + ": \"" + printable(o.path) +
           "\" lies outside the preset's folder (read anyway; absolute or ../ paths in a shared preset can read your "
           "files)";
}

std::string leaving_paths_note(const std::string& what, const std::vector<OutsidePath>& paths) {
    std::string note = printable(what) + " reads files outside its folder:";
    for (size_t i = 0; i < paths.size(); ++i)
        note += (i ? ", " : " ") + paths[i].key + " \"" + printable(paths[i].path) + "\"";
    return note;
}

}  // namespace furlab
