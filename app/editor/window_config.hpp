// window_config.hpp: the editor window's size kept between sessions, in window.json
// of the config folder (config_dir.hpp). A file that cannot be used (not JSON, not an
// object, a value of the wrong type, not a regular file, too large, unreadable) is
// treated as absent, with one warning naming it: a bad file never stops the editor.
// Saving goes through io/atomic_file.hpp, so a crash never leaves half a file. No
// GLFW here: the editor passes the sizes in and out.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

namespace furlab {

struct WindowConfig {
    int width = 1280, height = 800;
    bool operator==(const WindowConfig&) const = default;
};

// Larger than any window.json furlab writes by far; a larger file is not one of ours.
constexpr std::size_t kMaxWindowConfigBytes = 64 * 1024;

// The saved size (each side clamped to 320..8192 by 240..8192), or the defaults when
// `file` does not exist (silently) or cannot be used (one warning line on `warn`).
// Never blocks on a FIFO or device in its place.
WindowConfig load_window_config(const std::filesystem::path& file, std::ostream& warn);

// Writes `config` to `file` atomically; false with the reason in `error`.
bool save_window_config(const std::filesystem::path& file, const WindowConfig& config, std::string& error);

}  // namespace furlab
