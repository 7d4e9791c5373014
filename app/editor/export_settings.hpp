// export_settings.hpp: from the export dialog's fields (ui/export_dialog.hpp) to the
// settings the frame loop takes (app/cli/frame_export.hpp), with every refusal said
// in the dialog's words before anything is drawn: a frame count, fps or size out of
// range, a name whose ending is not the chosen format's, a folder that does not exist
// or is not a folder. "~/" stands for the home folder. The last word is
// check_export's, the command line's own check, so the two accept the same patterns.
// Also the dialog's default path, and the command line that makes the same frames.
// No GL, no ImGui.
#pragma once

#include "app/cli/frame_export.hpp"
#include "renderer/camera.hpp"
#include "ui/export_dialog.hpp"

#include <optional>
#include <string>

namespace furlab::cli {

inline constexpr int kMaxExportSize = 8192;

// The settings and format, or nullopt with the reason in `message`.
std::optional<ExportSettings> export_settings_from(const ExportDialogState& dialog, ExportKind& kind,
                                                   std::string& message);

// "~/x" with $HOME for "~" (unchanged without a HOME or a leading "~/").
std::string expand_home(const std::string& path);

// Where a turntable goes by default, named after the artist's preset (its name and
// "-turntable", else furlab-turntable) with the format's ending: into the folder the
// last export went to (kept across sessions) while it is a folder, else next to the
// preset file, else into the home folder.
std::string default_export_path(const std::string& preset_path, ExportFormat format,
                                const std::string& last_folder = "");

// The `furlab render` command line that draws the same frames as an export of `look`
// with `s` at `width`x`height` from `camera` (its shift ignored): every parameter
// that differs from its default as a --set, the camera as --view YAW,PITCH,DISTANCE
// and --target X,Y,Z, written exactly enough to come back bit for bit, and quoted for
// a POSIX shell. The shaders' own parameters cannot be set there: `left_out` says
// when the look sets any (the command then draws them at their defaults).
std::string export_command(const ExportSettings& s, const Look& look, const Camera& camera, int width,
                           int height, const std::string& shader_dir, bool& left_out);

// (shell_word, which quotes the command's words: params/setting_text.hpp.)

}  // namespace furlab::cli
