// shader_folders.hpp: the artist's own shader folders. The program's shipped shaders
// are never edited in place: the editor's first save copies the folder to
// $XDG_DATA_HOME/furlab/shaders/NAME (by default ~/.local/share/furlab/shaders) and
// edits the copy. A preset records the folder it was made with by that NAME
// ("shipped" for the program's own), and `preset check` says when a preset names one
// that is not here. Files only; no GL, no ImGui.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

// $XDG_DATA_HOME/furlab/shaders, else ~/.local/share/furlab/shaders; empty when
// neither XDG_DATA_HOME nor HOME is set. Not created here.
std::filesystem::path user_shader_root();

// The artist's shader folders under `root` (those with at least one shader file),
// by name, sorted.
std::vector<std::string> user_shader_folders(const std::filesystem::path& root);

// Copies the shader files of `from` into a new folder `root`/NAME, NAME being
// "my-shaders" or, when that is taken, "my-shaders-2", "-3", ...; the files are
// written to a temporary folder first and renamed into place, so a copy is whole or
// absent. The new folder, or nullopt with `error`.
std::optional<std::filesystem::path> copy_shader_folder(const std::filesystem::path& from,
                                                        const std::filesystem::path& root, std::string& error);

// How a preset names `dir`: "shipped" for the program's own folder, NAME for a folder
// under `root`, else the folder's path.
std::string shader_folder_name(const std::filesystem::path& dir, const std::filesystem::path& root);

// Whether a preset's `name` is a folder here: "shipped" (or empty: a preset from
// before the name was recorded), a folder under `root`, or an existing folder path.
bool shader_folder_exists(const std::string& name, const std::filesystem::path& root);

}  // namespace furlab
