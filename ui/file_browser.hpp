// file_browser.hpp: the editor's "Open model..." window, a small file browser in
// ImGui: the current folder as a path one can type into (a folder goes there, a mesh
// file is chosen), its folders (".." first) and the files of the formats that load
// (OBJ, glTF/GLB, FBX, PLY, STL, Collada), and the last models opened. The listing
// and the typed-path rules are plain functions, testable without a window. Not here:
// loading the chosen file (the editor's worker), keeping the recent list (the
// session file), closing on Escape (the editor's popups rule). No GL, no GLFW.
#pragma once

#include "ui/param_panel.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

// How many recently opened models the browser offers.
inline constexpr std::size_t kRecentModels = 6;

// Whether `name` ends in one of the mesh extensions import_mesh reads, in any case.
bool is_mesh_file_name(const std::string& name);

struct BrowserEntry {
    std::string name;
    bool folder = false;
};

// What the browser lists in `folder`: ".." (unless it is the root), the folders, then
// the mesh files, each part sorted by name; hidden entries (".name") are left out.
// Empty with `error` when the folder cannot be read.
std::vector<BrowserEntry> list_folder(const std::filesystem::path& folder, std::string& error);

// `path` to the front of `recent`, once, the list cut to kRecentModels.
void remember_model(std::vector<std::string>& recent, const std::string& path);

struct FileBrowserState {
    bool open = false;
    std::filesystem::path folder;  // absolute, normal
    char typed[1024] = {};         // the path box
    std::vector<BrowserEntry> entries;
    std::string error;             // the last listing's or typed path's, shown in red
    std::vector<std::string> recent;  // most recent first (kept in the session)
    bool focus_path = false;       // put the keyboard in the path box on the next frame
    WidgetRect path_rect{};        // for tests
};

// Opens the browser in `folder` (the current model's, or the working directory).
void open_file_browser(FileBrowserState& s, const std::filesystem::path& folder);
// Lists `folder` and shows its path in the path box.
void browse_to(FileBrowserState& s, const std::filesystem::path& folder);
// What Enter in the path box does with `text` (relative to the current folder): a
// folder is browsed to; a mesh file is chosen (its path returned); anything else is
// an error line in the browser.
std::optional<std::string> enter_path(FileBrowserState& s, const std::string& text);

// The window, while s.open; the file chosen this frame (the browser then closes).
std::optional<std::string> draw_file_browser(FileBrowserState& s);

}  // namespace furlab
