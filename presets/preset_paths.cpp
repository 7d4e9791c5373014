// preset_paths.cpp: file paths in presets (the `model` mesh, the maps): read relative to the
// preset file's folder, written relative to it when the file lies inside it, so a
// folder holding a preset and its model can move as a whole. On the command line
// paths stay relative to the working directory; this file is only about presets.
#include "presets/preset.hpp"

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

FurParams relative_preset_paths(const FurParams& p, const fs::path& preset_file) {
    FurParams out = p;
    const fs::path folder = fs::absolute(preset_file).parent_path().lexically_normal();
    for (const FieldInfo& f : fields()) {
        std::string* path = file_path_of(f, out);
        if (!path) continue;
        std::string& v = *path;
        const fs::path rel = fs::absolute(v).lexically_normal().lexically_relative(folder);
        // Inside the folder: no step up. Outside: kept as it is (absolute or as given).
        if (!rel.empty() && *rel.begin() != "..") v = rel.string();
    }
    return out;
}

}  // namespace furlab
