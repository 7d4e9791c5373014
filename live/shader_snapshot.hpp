// shader_snapshot.hpp: the last shader folder that built, kept in the editor's config
// folder, one copy per shader folder. The editor refreshes it after every build that
// succeeds; when a folder does not build at start-up (the artist quit with a broken
// file, or broke it while furlab was closed), the editor draws with this copy, opens
// the shader editor on the errors, and moves to the folder itself once it builds, so
// a broken shader never locks the artist out of the tool they fix it with.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace furlab {

// Where the copy of `shader_dir` lives under `config_dir` (a name made from the
// folder's absolute path, so different folders keep different copies).
std::filesystem::path shader_snapshot_dir(const std::filesystem::path& config_dir,
                                          const std::filesystem::path& shader_dir);

// Copies the shader files of `shader_dir` to `snapshot` (replacing what was there:
// written beside it and swapped in, so a crash leaves the old copy or the new one).
bool save_shader_snapshot(const std::filesystem::path& shader_dir, const std::filesystem::path& snapshot,
                          std::string& error);

// The copy, if there is one with a shell.vert in it.
std::optional<std::filesystem::path> find_shader_snapshot(const std::filesystem::path& snapshot);

}  // namespace furlab
