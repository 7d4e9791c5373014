// shader_snapshot.cpp: the last good copy of a shader folder (see header).
#include "live/shader_snapshot.hpp"

#include "renderer/program_table.hpp"
#include "renderer/shader_files.hpp"

#include <cstdio>
#include <functional>
#include <unistd.h>

namespace furlab {

namespace fs = std::filesystem;

fs::path shader_snapshot_dir(const fs::path& config_dir, const fs::path& shader_dir) {
    std::error_code ec;
    fs::path abs = fs::weakly_canonical(fs::absolute(shader_dir, ec), ec);
    char name[32];
    std::snprintf(name, sizeof name, "%016zx", std::hash<std::string>{}(abs.string()));
    return config_dir / "last-good-shaders" / name;
}

bool save_shader_snapshot(const fs::path& shader_dir, const fs::path& snapshot, std::string& error) {
    std::error_code ec;
    const fs::path fresh = snapshot.string() + ".new-" + std::to_string(::getpid());
    const fs::path old = snapshot.string() + ".old-" + std::to_string(::getpid());
    fs::remove_all(fresh, ec);
    fs::create_directories(fresh, ec);
    if (ec) {
        error = fresh.string() + ": " + ec.message();
        return false;
    }
    for (const fs::path& file : list_shader_files(shader_dir)) {
        fs::copy_file(file, fresh / file.filename(), fs::copy_options::overwrite_existing, ec);
        if (ec) {
            error = file.string() + ": " + ec.message();
            fs::remove_all(fresh, ec);
            return false;
        }
    }
    // Swap the new copy in; in between, the old one is still there under another name.
    fs::remove_all(old, ec);
    if (fs::exists(snapshot)) fs::rename(snapshot, old, ec);
    fs::rename(fresh, snapshot, ec);
    if (ec) {
        error = snapshot.string() + ": " + ec.message();
        return false;
    }
    fs::remove_all(old, ec);
    return true;
}

std::optional<fs::path> find_shader_snapshot(const fs::path& snapshot) {
    std::error_code ec;
    if (fs::is_regular_file(snapshot / kProgramTable.front().vert, ec)) return snapshot;
    return std::nullopt;
}

}  // namespace furlab
