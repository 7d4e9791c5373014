// shader_documents.hpp: the file side of the in-app shader editor
// (ui/shader_editor_panel.hpp draws it): which files the shader folder has, opening,
// saving and reverting them, and what to do when a file changes on disk. A save is
// atomic (temporary file and rename, so a crash never leaves half a shader) and is
// marked as seen by the folder watch, because the editor rebuilds the shaders itself
// after its own save: one save, one reload. Compiler diagnostics become line marks on
// the documents they point at. No GL, no ImGui.
#pragma once

#include "live/shader_watch.hpp"
#include "renderer/shader_diagnostic.hpp"

#include <filesystem>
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

// The shader folder's files as the editor holds them: which one is open, the
// marks of the last build and the message of the last save or revert.
struct ShaderDocumentSet {
    std::vector<ShaderDocument> docs;
    int current = -1;                   // index into docs, -1: none open
    std::vector<ShaderLineMark> marks;  // of the last build; cleared when it succeeds
    std::vector<std::string> messages;  // of the last save or revert
    int scroll_to_line = 0;             // set by the app (a click on an error): shown next frame
};

// Lists the shader files of `dir` (sorted by name) in `state.docs`, keeping documents
// already there (and their edits); files that went away and have no edits are dropped.
void refresh_documents(ShaderDocumentSet& state, const std::filesystem::path& dir);

// Reads the document from disk (text and disk both become the file's content).
bool open_document(ShaderDocument& doc, std::string& error);
// Writes the buffer atomically and tells `watch` it has seen the result. On failure
// the file on disk is unchanged and `error` says why.
bool save_document(ShaderDocument& doc, ShaderWatch* watch, std::string& error);
// The buffer back to the file on disk.
bool revert_document(ShaderDocument& doc, std::string& error);

// The watch reported `file` changed. A document without edits takes the new content;
// one with edits keeps them and records the new content for the artist to choose.
// A new file is added to the list. Returns the index of the document, -1 if none.
int document_changed_on_disk(ShaderDocumentSet& state, const std::filesystem::path& file);

// The index of the document whose path is `file` (as a diagnostic names it), or -1.
int find_document(const ShaderDocumentSet& state, const std::string& file);

// Makes `file` the open document, read from disk unless it is already (its edits are
// kept), scrolled to `line` (0: where it was). Returns its index; -1 with `error`
// empty when the folder has no such file, or with `error` set when it cannot be read.
int show_document(ShaderDocumentSet& state, const std::string& file, int line, std::string& error);

// Replaces the line marks with `diags` (empty after a good build).
void set_marks(ShaderDocumentSet& state, const std::vector<ShaderDiagnostic>& diags);

}  // namespace furlab
