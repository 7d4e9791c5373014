// config_dir.hpp: where the editor keeps its state ($XDG_CONFIG_HOME/furlab, by
// default ~/.config/furlab), never the working directory.
#pragma once

#include <filesystem>

namespace furlab {

// Creates the folder if needed; empty path if neither XDG_CONFIG_HOME nor HOME is set.
std::filesystem::path config_dir();

}  // namespace furlab
