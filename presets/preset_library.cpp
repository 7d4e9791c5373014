// preset_library.cpp: the library and user preset folders, their listing, the
// library test and file names for new presets (see header).
#include "presets/preset_library.hpp"

#include "presets/preset.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace furlab {

namespace fs = std::filesystem;

fs::path library_preset_dir() {
    for (const char* d : {FURLAB_SOURCE_PRESET_DIR, FURLAB_INSTALL_PRESET_DIR}) {
        std::error_code ec;
        if (fs::is_directory(d, ec)) return d;
    }
    return {};
}

fs::path user_preset_dir() {
    fs::path base;
    if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) base = xdg;
    else if (const char* home = std::getenv("HOME"); home && *home) base = fs::path(home) / ".local/share";
    else return {};
    return base / "furlab" / "presets";
}

namespace {

// Absolute, with "." and ".." gone and links resolved as far as the path exists.
fs::path resolved(const fs::path& p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(p, ec);
    if (ec) r = fs::absolute(p, ec).lexically_normal();
    return r;
}

}  // namespace

bool is_library_preset(const fs::path& path, const fs::path& library) {
    if (library.empty() || path.empty()) return false;
    const fs::path file = resolved(path), dir = resolved(library);
    // Component by component: a string prefix would put "library-old/x" in "library".
    auto f = file.begin();
    for (auto d = dir.begin(); d != dir.end(); ++d, ++f) {
        if (d->empty()) continue;  // the empty last part of a folder written with a slash
        if (f == file.end() || *f != *d) return false;
    }
    return f != file.end();
}

bool is_library_preset(const fs::path& path) { return is_library_preset(path, library_preset_dir()); }

std::vector<PresetEntry> scan_presets(const fs::path& library, const fs::path& user) {
    std::vector<PresetEntry> out;
    for (auto [dir, in_library] : {std::pair{library, true}, std::pair{user, false}}) {
        std::error_code ec;
        if (dir.empty() || !fs::is_directory(dir, ec)) continue;
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (e.path().extension() == ".json") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            PresetLoad l = load_preset_file(f.string());
            PresetEntry e;
            e.name = l.ok && !l.preset.name.empty() ? l.preset.name : f.stem().string();
            e.path = f.string();
            e.library = in_library;
            if (l.ok) e.description = l.preset.description;
            if (const fs::path t = thumbnail_path(f); fs::is_regular_file(t, ec)) e.thumbnail = t.string();
            out.push_back(std::move(e));
        }
    }
    return out;
}

fs::path thumbnail_path(const fs::path& path) { return fs::path(path).replace_extension(".png"); }

std::vector<PresetEntry> scan_presets() { return scan_presets(library_preset_dir(), user_preset_dir()); }

std::string slug(const std::string& name) {
    std::string s;
    for (char c : name) {
        if (std::isalnum(static_cast<unsigned char>(c))) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        else if (!s.empty() && s.back() != '-') s += '-';
    }
    while (!s.empty() && s.back() == '-') s.pop_back();
    return s.empty() ? "preset" : s;
}

}  // namespace furlab
