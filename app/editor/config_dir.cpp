// config_dir.cpp: the editor's configuration folder (see header).
#include "app/editor/config_dir.hpp"

#include <cstdlib>

namespace furlab {

std::filesystem::path config_dir() {
    std::filesystem::path base;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) base = xdg;
    else if (const char* home = std::getenv("HOME"); home && *home) base = std::filesystem::path(home) / ".config";
    else return {};
    std::filesystem::path dir = base / "furlab";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return ec ? std::filesystem::path() : dir;
}

}  // namespace furlab
