// shader_folders.cpp: the artist's shader folders, found and copied (see header).
#include "live/shader_folders.hpp"

#include "renderer/shader_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>

namespace furlab {

namespace fs = std::filesystem;

fs::path user_shader_root() {
    if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) return fs::path(xdg) / "furlab" / "shaders";
    if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".local/share/furlab/shaders";
    return {};
}

std::vector<std::string> user_shader_folders(const fs::path& root) {
    std::vector<std::string> out;
    std::error_code ec;
    if (root.empty() || !fs::is_directory(root, ec)) return out;
    for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
        const std::string name = e.path().filename().string();
        // Not the temporary folder of a copy under way (".copy-PID").
        if (!name.empty() && name[0] != '.' && e.is_directory(ec) && !list_shader_files(e.path()).empty())
            out.push_back(name);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::optional<fs::path> copy_shader_folder(const fs::path& from, const fs::path& root, std::string& error) {
    if (root.empty()) {
        error = "no folder for your shaders: neither XDG_DATA_HOME nor HOME is set";
        return std::nullopt;
    }
    const std::vector<fs::path> files = list_shader_files(from);
    if (files.empty()) {
        error = from.string() + ": no shader files to copy";
        return std::nullopt;
    }
    std::error_code ec;
    fs::create_directories(root, ec);
    if (ec) {
        error = root.string() + ": " + ec.message();
        return std::nullopt;
    }
    fs::path target = root / "my-shaders";
    for (int n = 2; fs::exists(target, ec) && n < 1000; ++n) target = root / ("my-shaders-" + std::to_string(n));
    const fs::path temporary = root / (".copy-" + std::to_string(::getpid()));
    fs::remove_all(temporary, ec);
    fs::create_directory(temporary, ec);
    for (const fs::path& file : files) {
        if (!ec) fs::copy_file(file, temporary / file.filename(), fs::copy_options::overwrite_existing, ec);
        if (ec) error = file.string() + ": " + ec.message();
    }
    if (!ec) fs::rename(temporary, target, ec);
    if (ec) {
        if (error.empty()) error = target.string() + ": " + ec.message();
        std::error_code ignored;
        fs::remove_all(temporary, ignored);
        return std::nullopt;
    }
    return target;
}

std::string shader_folder_name(const fs::path& dir, const fs::path& root) {
    if (is_shipped_shader_dir(dir)) return "shipped";
    std::error_code ec;
    const fs::path d = fs::weakly_canonical(dir, ec), r = fs::weakly_canonical(root, ec);
    if (!root.empty() && d.parent_path() == r) return d.filename().string();
    return dir.string();
}

bool shader_folder_exists(const std::string& name, const fs::path& root) {
    if (name.empty() || name == "shipped") return true;
    std::error_code ec;
    // A bare name is a folder under the root; anything with a slash is a path.
    if (name.find('/') == std::string::npos) return !root.empty() && fs::is_directory(root / name, ec);
    return fs::is_directory(name, ec);
}

}  // namespace furlab
