// shader_editor_panel.hpp: furlab's own shader editor window: the files of the shader
// folder on the left (a '*' on those with unsaved edits; a bar beside them drags to
// give the code more room), the open file in a
// multiline editor with line numbers, the lines that have diagnostics marked in red
// with their messages on hover and listed below, Save (Ctrl+S) and Revert (asks first
// when it would drop edits). When a file that has unsaved edits changes on disk, it
// asks which version to keep instead of silently dropping either.
// Like the preset panel it only draws and reports what the artist asked for; the app
// reads, writes and reloads the files (live/shader_documents.hpp). No GL, no files.
#pragma once

#include "live/shader_documents.hpp"
#include "ui/param_panel.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furlab {

// The documents (live/shader_documents.hpp) and what this window adds to show them.
struct ShaderEditorState : ShaderDocumentSet {
    bool confirm_revert = false;      // the revert confirmation is open
    // The document shown last frame: the question ends when the app shows another.
    int shown = -1;
    // Filled each frame: whether the window (or its editor) has the keyboard focus,
    // which decides where Ctrl+S goes, and where the widgets are, for tests.
    bool focused = false;
    bool text_active = false;
    int caret_line = 1;
    int first_visible_line = 1, last_visible_line = 1;  // of the code area, this frame
    float code_view_height = 0;  // the caret is kept in view when this changes too
    // The file list's width, set by dragging the bar between it and the code (0: as
    // wide as the longest name; double-click the bar to go back to that).
    float files_width = 0;
    std::map<std::string, WidgetRect> rects;
    WidgetRect window{};  // the window's rectangle this frame (zero when collapsed or closed)
};

struct ShaderEditorAction {
    enum Kind {
        none,
        open,       // load docs[doc] from disk (it was selected and is not loaded yet)
        save,       // write docs[doc].text atomically, then rebuild the shaders
        revert,     // replace docs[doc].text with the file on disk
        take_disk,  // the artist chose the newer file on disk over their edits
        keep_mine,  // ... or their edits over it
    } kind = none;
    int doc = -1;
};

// The lines of `text` that `marks` put on `path`, 1-based, sorted, each once.
std::vector<int> marked_lines(const std::vector<ShaderLineMark>& marks, const std::string& path);

// Draws the window; `save_shortcut` is a Ctrl+S the app saw this frame (from its key
// queue, so that a short tap is not lost), taken when this window has the focus.
// Returns at most one action a frame.
ShaderEditorAction draw_shader_editor(ShaderEditorState& state, bool save_shortcut, bool* open);

// Auto-indent: what Enter adds after the newline just typed at `cursor` - 1 in
// `text`: the leading spaces and tabs of the line it ended, four spaces more when
// that line ends with "{".
std::string indent_after_newline(std::string_view text, size_t cursor);

}  // namespace furlab
