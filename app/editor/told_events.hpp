// told_events.hpp: what the editor last said on --test-events (the lines the window
// tests wait for, "furlab-event: ..."), so that each change is said once. The
// editor's product state (its look, preview, models, export, status line) holds
// none of it: this is the one place a test's bookkeeping lives, and without
// --test-events nothing reads it. Not here: the events' wording (each concern's
// file says its own) and the widgets' rectangles, which the UI needs too.
#pragma once

#include <set>
#include <string>

namespace furlab::cli {

struct ToldEvents {
    bool text_active = false;
    std::set<std::string> unsaved_shaders;
    int popups = 0;
    bool restore = false, search_active = false, help = false, ready = false;
    std::string typing = "off";  // "off", "on" (a text field), or the field being typed
    std::string panel, search, quit_button, stats, preset_hovered, coats, coat_widgets;
    std::string changed_only = "off";  // "on draws" and its keys, or "off"
    std::string copied, field_menu;    // the panel's last copy; a row menu's items
    std::string export_widgets;    // the export dialog's widgets
    std::string status_cut;        // the status message last said to be cut
    bool motion_lagging = false, timeline_shown = false;
    float brush_shown = -1;
    std::string restore_button;    // where the restore dialog's button was last said to be        // the brush circle's radius last said   // "motion lagging" / "motion settled"
    // Model loads: how many started, and the one uploaded whose first frame is not
    // yet said (its upload time; -1 none); the browser and the bar's buttons.
    int model_loads = 0;
    double model_loaded_at = -1;
    bool model_browser_open = false;
    std::string model_open_button, model_cancel;
    // Frames while interacting, said about once a second.
    struct {
        int frames = 0;
        float ms = 0;
    } interaction;
};

}  // namespace furlab::cli
