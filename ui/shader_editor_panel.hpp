// shader_editor_panel.hpp: furlab's own shader editor window: the files of the shader
// folder on the left (a '*' on those with unsaved edits), the open file in a
// multiline editor with line numbers, the lines that have diagnostics marked in red
// with their messages on hover and listed below, Save (Ctrl+S) and Revert (asks first
// when it would drop edits). When a file that has unsaved edits changes on disk, it
// asks which version to keep instead of silently dropping either.
// Like the preset panel it only draws and reports what the artist asked for; the app
// reads, writes and reloads the files (app/shader_documents.hpp). No GL, no files.
#pragma once

#include "ui/param_panel.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

struct ShaderDocument {
    std::string name;  // file name, as listed
    std::string path;  // where it is read from and saved to
    bool loaded = false;
    std::string disk;  // the file's content when it was opened, saved or reverted
    std::string text;  // the edit buffer
    // A newer content found on disk while the buffer had unsaved edits: the artist
    // chooses (the panel's "changed on disk" bar).
    std::optional<std::string> disk_changed;
    bool dirty() const { return loaded && text != disk; }
};

// A diagnostic placed on a line of a document (1-based; 0: no line, a link error).
struct ShaderLineMark {
    std::string path;
    int line = 0;
    std::string message;  // "error: ..." as the compiler said it
};

struct ShaderEditorState {
    std::vector<ShaderDocument> docs;
    int current = -1;                 // index into docs, -1: none open
    std::vector<ShaderLineMark> marks;  // of the last build; cleared when it succeeds
    std::vector<std::string> messages;  // of the last save or revert
    int scroll_to_line = 0;           // set by the app (a click on an error): shown next frame
    bool confirm_revert = false;      // the revert confirmation is open
    // Filled each frame: whether the window (or its editor) has the keyboard focus,
    // which decides where Ctrl+S goes, and where the widgets are, for tests.
    bool focused = false;
    bool text_active = false;
    int caret_line = 1;
    int first_visible_line = 1, last_visible_line = 1;  // of the code area, this frame
    float code_view_height = 0;  // the caret is kept in view when this changes too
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

}  // namespace furlab
