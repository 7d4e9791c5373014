// export_dialog.hpp: the editor's "Export turntable..." dialog (View menu, Ctrl+E): a
// modal sized to its content that asks for the clip (frames, degrees of turn, fps),
// its size, its format (a PNG sequence or one animated WebP) and where to write it,
// and, once started, shows the export's progress ("frame 12/24, 3.1 s left") with a
// Cancel button, above them the clip's first frame as it will be framed and the
// command line that makes the same frames. Escape is its Cancel: it stops a running export, or closes the
// dialog. Choosing a format moves the path's ending with it (turn.webp <->
// turn-%03d.png). It only draws and reports the choice; the app checks the settings
// (app/editor/export_settings.hpp), renders and writes. No GL, no files.
#pragma once

#include "ui/param_panel.hpp"

#include <map>
#include <string>

namespace furlab {

enum class ExportFormat { png_sequence = 0, webp = 1 };

struct ExportDialogState {
    bool open = false;  // set by the app (the menu, Ctrl+E); cleared by it to close
    int frames = 24;
    float degrees = 360.0f;
    float fps = 24.0f;
    int width = 640, height = 480;
    ExportFormat format = ExportFormat::webp;
    char path[1024] = "";
    std::string message;  // why the settings were refused, or why the export stopped
    struct Progress {
        bool running = false;
        float fraction = 0.0f;
        std::string text;  // "frame 12/24, 3.1 s left"
    } progress;
    std::map<std::string, WidgetRect> rects;  // fields and buttons, for tests
    // Set by the app while the dialog is open: the clip's first frame, small, as it
    // will be framed (no texture: none yet), and the `furlab render` command line that
    // draws the same frames (Copy puts it on the clipboard).
    // The box the first frame is shown in; the app draws it to fit, into a texture
    // whose first row is the picture's bottom (a GL render target's).
    static constexpr int kFirstFrameWidth = 240, kFirstFrameHeight = 180;
    struct FirstFrame {
        ImTextureID texture = nullptr;
        int width = 0, height = 0;
    } first_frame;
    std::string command;
    std::string command_note;  // what the command leaves out, if anything
};

enum class ExportDialogChoice {
    none,    // still asking, or exporting
    start,   // start the export with the settings in the state
    cancel,  // stop the export under way (its files are removed or never written)
    close,   // close the dialog (nothing running)
};

// Opens the modal when state.open is set; returns the choice once made.
ExportDialogChoice draw_export_dialog(ExportDialogState& state);

// `path` with its ending for `format`: "x.webp" <-> "x-%03d.png"; any other name
// gets the ending added.
std::string path_for_format(const std::string& path, ExportFormat format);

}  // namespace furlab
