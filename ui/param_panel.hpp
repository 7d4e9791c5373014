// param_panel.hpp: the parameter panel, generated from the field table: one row per
// field in a two-column grid (ui/property_grid.hpp: its name left, its widget right:
// slider, colour editor, checkbox, combo or direction by its type), a collapsing
// header per group that counts its changed settings (while the search box has text:
// only the fields that match it, under their groups' names; with "changed only", only
// the settings that differ from their defaults), a tooltip (description, range,
// default), a changed setting's name marked with its reset button at the row's end, a
// right-click "Reset to default" per widget and "Reset group" per header. A field
// added to the table appears here with no UI code. Edits go to Look in place;
// undo steps are recorded per completed edit. ImGui only: no GL, no GLFW.
#pragma once

#include "params/fur_params.hpp"
#include "params/look_revision.hpp"
#include "ui/edit_history.hpp"

#include <imgui.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace furlab {

struct WidgetRect {
    ImVec2 min, max;
    ImVec2 center() const { return ImVec2((min.x + max.x) * 0.5f, (min.y + max.y) * 0.5f); }
    static WidgetRect of_last_item();      // the widget just drawn
    static WidgetRect of_current_window();  // between Begin and End
};

struct PanelState {
    Look committed;                  // the look as of the last recorded undo step
    // Whether the look reads as `committed` (commit_edits), kept until either changes.
    LookRevision edited_revision, committed_revision;
    KeptComparison edit_unchanged;
    bool initialised = false;
    // Filled each frame, for tests and tools: which fields got a widget and where.
    std::vector<std::string> drawn;
    std::map<std::string, WidgetRect> rects;  // main widget of each field, screen space
    std::map<std::string, WidgetRect> group_rects;
    std::map<std::string, WidgetRect> swatches;  // the colour square of each colour field
    std::map<std::string, WidgetRect> name_rects;  // each field's name, the grid's left cell
    // "changed only" beside the search box: only the settings that differ from their
    // defaults are drawn (and only the groups that have one).
    bool only_changed = false;
    WidgetRect only_changed_rect;
    // A row's right-click menu (reset, copy value, paste value, copy as --set): its
    // items while it is open; what it last put on the clipboard; and what the app
    // should say (a pasted value that does not parse), which the app clears.
    std::map<std::string, WidgetRect> menu_rects;
    std::string copied, message;
    // The search box (draw_param_search): only fields matching it are drawn
    // (ui/param_search.hpp), under their group's name instead of a collapsing header.
    char search[64] = "";
    bool focus_search = false;  // Ctrl+F: the keyboard goes to the box next frame
    WidgetRect search_rect;
    bool search_active = false;  // the box has the keyboard
    bool fields_match = false, shader_params_match = false;  // this frame's search has a match
    // The "..." beside a file field (a map) was clicked: its key, for the app to open
    // its file browser (ui/file_browser.hpp); the app clears it.
    std::string browse_field;
    // The field whose value is being typed this frame (its key), empty for none: for tests.
    std::string typing;
    // View > Reset layout: the grid's name column goes back to its first width this frame.
    bool reset_columns = false;
};

// The search box, for the top of the panel.
void draw_param_search(PanelState& state);

// Which fields a draw_param_widgets call draws: all of them (the default), only one
// group's, or every group but that one. A panel drawn in two places (the editor puts
// the "scene" group, the model, beside its presets) draws `only` first, then
// `all_but`: the first call of a frame starts the state's lists, the second adds.
struct ParamPart {
    enum Which { all, only, all_but } which = all;
    std::string_view group;
    // And of those, which settings: all, the look's (scene, motion, view), or a coat's
    // (params/coats.hpp): those of coat `coat_index` of the look passed.
    enum Scopes { any, look, coat } scopes = any;
    int coat_index = 0;
    // A part of a coat past the first: put before each key in the state's lists
    // ("coats.1.length") and the ImGui ID scope of its widgets, so that two coats'
    // widgets never share an ID. The first coat's keys are the plain ones.
    std::string key_prefix() const {
        return scopes == coat && coat_index > 0 ? "coats." + std::to_string(coat_index) + "." : "";
    }

    ParamPart() = default;
    ParamPart(Which w, std::string_view g, Scopes s = any, int c = 0) : which(w), group(g), scopes(s), coat_index(c) {}
};

// Draws the fields' widgets into the current window. Returns true if a value changed.
bool draw_param_widgets(Look& params, PanelState& state, const ParamPart& part = {});

// The shaders' own annotated uniforms (from the renderer, as data) under a "shader
// parameters" header, and their annotation problems; values go to
// params.shader_params. Returns true if a value changed.
bool draw_shader_param_widgets(Look& params, const std::vector<ShaderParamDecl>& decls,
                               const std::vector<std::string>& issues, PanelState& state);
// After the fields and the shaders' own parameters: "no parameter matches ..." when
// the search finds none of either.
void draw_search_outcome(PanelState& s);

// After the widgets: turns a finished edit (no widget active any more, values differ
// from the last step) into one undo step. Call once per frame.
void commit_edits(const Look& params, PanelState& state, EditHistory& history);

// Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y, read from ImGui's keyboard state, unless a text
// field has the keyboard. Returns true if the look changed.
bool handle_undo_keys(Look& params, PanelState& state, EditHistory& history);
// The same for one key press the caller saw itself ('Z' or 'Y'), e.g. from a queue of
// window events, so that a tap shorter than a frame is not lost.
bool apply_undo_shortcut(char key, bool ctrl, bool shift, Look& params, PanelState& state,
                         EditHistory& history);

// Sets one field, or every field of a group, back to its default.
void reset_field(Look& params, const FieldInfo& field, int coat = 0);
void reset_group(Look& params, std::string_view group, int coat = 0);

}  // namespace furlab
