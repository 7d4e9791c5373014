// file_browser.hpp: the editor's small file browser in ImGui, for a model ("Open
// model...", mesh files: OBJ, glTF/GLB, FBX, PLY, STL, Collada) or a map (the "..."
// beside a map field: PNG and JPEG images): the current folder as a path one can type
// into (a folder goes there, a file is chosen), its folders (".." first) and the
// files of the kind, the last models opened, and for a map "No map" and a preview of
// the image under the pointer. The listing and the typed-path rules are plain
// functions, testable without a window. Not here: loading the chosen file (the
// editor's worker), the preview's pixels (the app decodes the image and hands over a
// texture: ui/ makes no GL calls), keeping the recent list (the session file), closing
// on Escape (the editor's popups rule). No GL, no GLFW.
#pragma once

#include "ui/param_panel.hpp"
#include "ui/preset_panel.hpp"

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
// Whether `name` ends in .png, .jpg or .jpeg, in any case: the maps' formats.
bool is_image_file_name(const std::string& name);

// What the browser chooses.
enum class BrowseFor { model, map };

struct BrowserEntry {
    std::string name;
    bool folder = false;
};

// What the browser lists in `folder`: ".." (unless it is the root), the folders, then
// the files of the kind `what` chooses, each part sorted by name; hidden entries
// (".name") are left out. Empty with `error` when the folder cannot be read.
std::vector<BrowserEntry> list_folder(const std::filesystem::path& folder, std::string& error,
                                      BrowseFor what = BrowseFor::model);

// `path` to the front of `recent`, once, the list cut to kRecentModels.
void remember_model(std::vector<std::string>& recent, const std::string& path);

struct FileBrowserState {
    BrowseFor what = BrowseFor::model;
    std::string field;  // a map browser's field key (e.g. "color_map"), for the app
    bool open = false;
    std::filesystem::path folder;  // absolute, normal
    char typed[1024] = {};         // the path box
    std::vector<BrowserEntry> entries;
    std::string error;             // the last listing's or typed path's, shown in red
    std::vector<std::string> recent;  // most recent first (kept in the session)
    bool focus_path = false;       // put the keyboard in the path box on the next frame
    WidgetRect path_rect{};        // for tests
    std::map<std::string, WidgetRect> rects;  // each entry by name, "No map", for tests
    // A map browser's preview: the file under the pointer (full path; kept when the
    // pointer leaves, so the picture stays), and what the app made of it: a texture
    // for `preview_of`, or why not in `preview_note`.
    std::string pointed;
    std::string preview_of;
    Thumbnail preview;
    std::string preview_note;
    bool uv_layout_asked = false;  // a map browser's "Export UV layout" was clicked (the app clears it)
};

// Opens the browser for `what` in `folder` (the current model's or map's, or the
// working directory).
void open_file_browser(FileBrowserState& s, const std::filesystem::path& folder, BrowseFor what = BrowseFor::model);
// Lists `folder` and shows its path in the path box.
void browse_to(FileBrowserState& s, const std::filesystem::path& folder);
// What Enter in the path box does with `text` (relative to the current folder): a
// folder is browsed to; a file of the kind is chosen (its path returned); anything
// else is an error line in the browser.
std::optional<std::string> enter_path(FileBrowserState& s, const std::string& text);

// The window, while s.open; the file chosen this frame (the browser then closes): a
// path, or for a map "" when "No map" was chosen.
std::optional<std::string> draw_file_browser(FileBrowserState& s);

}  // namespace furlab
