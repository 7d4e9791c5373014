// preset_paths.cpp: file paths in presets (the `model` mesh, the maps): read relative to the
// preset file's folder, written relative to it when the file lies inside it, so a
// folder holding a preset and its model can move as a whole. On the command line
// paths stay relative to the working directory; this file is only about presets.
// It decides which paths lie outside the folder (to warn about them on load, to say
// so on save); whether a file may be read at all is not decided here: it is read.
#include "presets/preset.hpp"

#include "io/printable.hpp"
#include "params/coats.hpp"

#include <optional>

namespace furlab {

namespace fs = std::filesystem;

namespace {
// Calls `fn(field, coat, path)` for every file path `p` holds: the look's (the model),
// then each coat's maps, coat 0's first. `P` is Look or const Look.
template <class P, class Fn> void for_each_path(P& p, Fn&& fn) {
    for (int c = 0; c < coat_count(p); ++c) {
        for (const FieldInfo& f : fields()) {
            if (c > 0 && f.scope != Scope::coat) continue;
            if (auto* path = file_path_of(f, p, c)) fn(f, c, *path);
        }
    }
}
// The path of `f` in coat `c` of `base`, if it has one (a coat `base` lacks has none).
const std::string* base_path(const FieldInfo& f, int c, const Look& base) {
    if (f.scope != Scope::coat) c = 0;
    return c < coat_count(base) ? file_path_of(f, base, c) : nullptr;
}
// How the command line and the notes name a coat's field: "coats.1.density_map".
std::string setting_key(const FieldInfo& f, int c) {
    return f.scope == Scope::coat && c > 0 ? "coats." + std::to_string(c) + "." + std::string(f.key) : std::string(f.key);
}
}  // namespace

void resolve_preset_paths(Look& p, const Look& base, const fs::path& preset_file) {
    for_each_path(p, [&](const FieldInfo& f, int c, std::string& v) {
        // A path the preset left out (kept from `base`) is not the preset's to resolve.
        const std::string* kept = base_path(f, c, base);
        if ((kept && v == *kept) || fs::path(v).is_absolute()) return;
        v = (preset_file.parent_path() / v).lexically_normal().string();
    });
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

Look relative_preset_paths(const Look& p, const fs::path& preset_file) {
    Look out = p;
    const fs::path folder = folder_of(preset_file);
    for_each_path(out, [&](const FieldInfo&, int, std::string& path) {
        // Inside the folder: no step up. Outside: kept as it is (absolute or as given).
        if (std::optional<std::string> rel = inside(path, folder)) path = *rel;
    });
    return out;
}

std::vector<OutsidePath> outside_preset_paths(const Look& p, const fs::path& preset_file) {
    std::vector<OutsidePath> out;
    const fs::path folder = folder_of(preset_file);
    for_each_path(p, [&](const FieldInfo& f, int c, const std::string& path) {
        if (!inside(path, folder)) out.push_back({setting_key(f, c), path, json_pointer(f, c)});
    });
    return out;
}

std::vector<OutsidePath> leaving_preset_paths(const Look& p, const Look& base, bool version_1) {
    std::vector<OutsidePath> out;
    for_each_path(p, [&](const FieldInfo& f, int c, const std::string& path) {
        // As resolve_preset_paths: a path kept from `base` is not the preset's.
        const std::string* kept = base_path(f, c, base);
        if (kept && path == *kept) return;
        // Lexical, as the folder's own rule on save: "maps/../../x" is "../x". A
        // symlink inside the folder that points out is not seen; it is the artist's.
        const fs::path written(path);
        const fs::path normal = written.lexically_normal();
        if (written.is_absolute() || (!normal.empty() && *normal.begin() == ".."))
            out.push_back({setting_key(f, c), path, version_1 ? "/params/" + std::string(f.key) : json_pointer(f, c)});
    });
    return out;
}

std::vector<OutsidePath> all_preset_paths(const Look& p) {
    std::vector<OutsidePath> out;
    for_each_path(p, [&](const FieldInfo& f, int c, const std::string& path) {
        out.push_back({setting_key(f, c), path, json_pointer(f, c)});
    });
    return out;
}

std::string leaving_path_warning(const OutsidePath& o) {
    return o.pointer + ": \"" + printable(o.path) +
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
