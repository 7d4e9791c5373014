// shader_files.cpp: shader folder lookup and file reading (see header).
#include "renderer/shader_files.hpp"

#include "io/file_read.hpp"
#include "renderer/program_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace furlab {

std::optional<std::filesystem::path> find_shader_dir(const std::string& override_dir, std::string& error) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!override_dir.empty()) {
        fs::path p(override_dir);
        if (!fs::is_directory(p, ec)) {
            error = override_dir + ": shader folder not found";
            return std::nullopt;
        }
        return p;
    }
    if (const char* env = std::getenv("FURLAB_SHADERS"); env && *env) {
        fs::path p(env);
        if (!fs::is_directory(p, ec)) {
            error = std::string(env) + " (from FURLAB_SHADERS): shader folder not found";
            return std::nullopt;
        }
        return p;
    }
    for (const char* candidate : {FURLAB_SOURCE_SHADER_DIR, FURLAB_INSTALL_SHADER_DIR}) {
        fs::path p(candidate);
        // A folder with the first program's vertex shader is a shader folder.
        if (fs::exists(p / kProgramTable.front().vert, ec)) return p;
    }
    error = std::string("no shader folder found (looked in ") + FURLAB_SOURCE_SHADER_DIR + " and " +
            FURLAB_INSTALL_SHADER_DIR + "); pass --shaders DIR";
    return std::nullopt;
}

std::optional<std::filesystem::path> shipped_shader_dir() {
    std::error_code ec;
    for (const char* candidate : {FURLAB_SOURCE_SHADER_DIR, FURLAB_INSTALL_SHADER_DIR}) {
        std::filesystem::path p(candidate);
        if (std::filesystem::exists(p / kProgramTable.front().vert, ec)) return p;
    }
    return std::nullopt;
}

bool is_shipped_shader_dir(const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path mine = fs::weakly_canonical(dir, ec);
    if (ec) return false;
    for (const char* candidate : {FURLAB_SOURCE_SHADER_DIR, FURLAB_INSTALL_SHADER_DIR}) {
        const fs::path shipped = fs::weakly_canonical(candidate, ec);
        if (!ec && shipped == mine) return true;
    }
    return false;
}

std::optional<std::string> read_text_file(const std::filesystem::path& path, std::string& error) {
    return read_text(path, kMaxShaderBytes, error);
}

bool is_shader_file(const std::filesystem::path& path) {
    const auto ext = path.extension();
    return ext == ".vert" || ext == ".frag" || ext == ".glsl";
}

std::vector<std::filesystem::path> list_shader_files(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
        if (e.is_regular_file(ec) && is_shader_file(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace furlab
