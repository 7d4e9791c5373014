// shader_documents.cpp: the in-app shader editor's files (see header).
#include "live/shader_documents.hpp"

#include "io/atomic_file.hpp"
#include "renderer/shader_files.hpp"

#include <algorithm>

namespace furlab {

namespace fs = std::filesystem;

namespace {
ShaderDocument unopened(const fs::path& file) {
    ShaderDocument d;
    d.name = file.filename().string();
    d.path = file.string();
    return d;
}

bool same_file(const std::string& a, const std::string& b) {
    if (a == b) return true;
    std::error_code ec;
    fs::path na = fs::weakly_canonical(a, ec), nb = fs::weakly_canonical(b, ec);
    return !ec && na == nb;
}
}  // namespace

void refresh_documents(ShaderDocumentSet& state, const fs::path& dir) {
    const std::vector<fs::path> files = list_shader_files(dir);
    const std::string current = state.current >= 0 && state.current < static_cast<int>(state.docs.size())
                                    ? state.docs[static_cast<size_t>(state.current)].path
                                    : std::string();
    std::vector<ShaderDocument> docs;
    for (const fs::path& f : files) {
        int old = find_document(state, f.string());
        if (old >= 0) docs.push_back(std::move(state.docs[static_cast<size_t>(old)]));
        else docs.push_back(unopened(f));
    }
    // A document with unsaved edits stays listed even if its file went away: saving
    // it writes the file again.
    for (ShaderDocument& d : state.docs)
        if (!d.path.empty() && d.dirty() && std::none_of(docs.begin(), docs.end(), [&](const ShaderDocument& n) {
                return n.path == d.path;
            }))
            docs.push_back(std::move(d));
    state.docs = std::move(docs);
    state.current = current.empty() ? -1 : find_document(state, current);
}

bool open_document(ShaderDocument& doc, std::string& error) {
    auto text = read_text_file(doc.path, error);
    if (!text) return false;
    doc.disk = doc.text = *text;
    doc.disk_changed.reset();
    doc.loaded = true;
    return true;
}

bool save_document(ShaderDocument& doc, ShaderWatch* watch, std::string& error) {
    if (!write_file_atomically(doc.path, doc.text, error)) return false;
    doc.disk = doc.text;
    doc.disk_changed.reset();
    if (watch) watch->mark_seen(doc.path);
    return true;
}

bool revert_document(ShaderDocument& doc, std::string& error) { return open_document(doc, error); }

int document_changed_on_disk(ShaderDocumentSet& state, const fs::path& file) {
    int index = find_document(state, file.string());
    if (index < 0) {
        if (!is_shader_file(file)) return -1;
        state.docs.push_back(unopened(file));
        std::string current = state.current >= 0 ? state.docs[static_cast<size_t>(state.current)].path : "";
        std::sort(state.docs.begin(), state.docs.end(),
                  [](const ShaderDocument& a, const ShaderDocument& b) { return a.name < b.name; });
        if (!current.empty()) state.current = find_document(state, current);
        return find_document(state, file.string());
    }
    ShaderDocument& doc = state.docs[static_cast<size_t>(index)];
    if (!doc.loaded) return index;  // read when it is opened
    std::string error;
    auto text = read_text_file(doc.path, error);
    if (!text || *text == doc.disk) return index;
    if (!doc.dirty()) {
        doc.text = doc.disk = *text;
        doc.disk_changed.reset();
    } else if (*text == doc.text) {
        doc.disk = *text;  // someone saved exactly these edits
        doc.disk_changed.reset();
    } else {
        doc.disk_changed = *text;
    }
    return index;
}

int find_document(const ShaderDocumentSet& state, const std::string& file) {
    for (size_t i = 0; i < state.docs.size(); ++i)
        if (state.docs[i].path == file) return static_cast<int>(i);
    for (size_t i = 0; i < state.docs.size(); ++i)
        if (same_file(state.docs[i].path, file)) return static_cast<int>(i);
    return -1;
}

int show_document(ShaderDocumentSet& state, const std::string& file, int line, std::string& error) {
    error.clear();
    const int index = find_document(state, file);
    if (index < 0) return -1;
    ShaderDocument& doc = state.docs[static_cast<size_t>(index)];
    if (!doc.loaded && !open_document(doc, error)) return -1;
    state.current = index;
    if (line > 0) state.scroll_to_line = line;
    return index;
}

void set_marks(ShaderDocumentSet& state, const std::vector<ShaderDiagnostic>& diags) {
    state.marks.clear();
    for (const ShaderDiagnostic& d : diags) {
        int doc = find_document(state, d.file);
        std::string path = doc >= 0 ? state.docs[static_cast<size_t>(doc)].path : d.file;
        state.marks.push_back({path, d.line, d.severity + ": " + d.message});
    }
}

}  // namespace furlab
