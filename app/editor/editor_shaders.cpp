// editor_shaders.cpp: the Editor's shader session: building the shaders at start (on
// the last good copy when the folder does not build), the in-app shader editor's
// actions, the watch on the folder for saves from other editors, the reload, the
// errors window, and the report of how long a reload took to reach the screen.
// Watching, documents, validation and snapshots themselves are live/'s.
#include "app/editor/editor.hpp"

#include "live/shader_documents.hpp"
#include "live/shader_folders.hpp"
#include "live/shader_reload.hpp"
#include "live/shader_snapshot.hpp"
#include "renderer/shader_files.hpp"

#include <epoxy/gl.h>
#include <imgui.h>

#include <cstdio>
#include <cstdlib>

namespace furlab::cli {

void Editor::start_shaders() {
    Shaders& s = shaders_;
    std::vector<ShaderDiagnostic> diags;
    renderer_ = Renderer::create(shader_dir_, diags, assets_);
    if (!renderer_) s.start_errors = unique_diagnostics(diags);
    for (const ShaderDiagnostic& d : s.start_errors) err_ << d.to_string() << "\n";
    // A folder that does not build: draw with its last good copy (shader_snapshot.hpp)
    // and let the artist fix it here; without a copy there is nothing to draw with.
    if (!config_.empty()) s.snapshot = shader_snapshot_dir(config_, shader_dir_);
    if (!renderer_ && !s.snapshot.empty()) {
        if (auto copy = find_shader_snapshot(s.snapshot)) {
            std::vector<ShaderDiagnostic> copy_diags;
            renderer_ = Renderer::create(*copy, copy_diags, assets_);
            s.on_snapshot = renderer_ != nullptr;
            if (s.on_snapshot)
                err_ << "furlab: the shaders in " << shader_dir_.string()
                     << " do not build (see above); drawing with the last good copy of them (" << copy->string()
                     << ") until they do\n";
        }
    }
    if (!renderer_) {
        err_ << "furlab: the shaders in " << shader_dir_.string() << " do not build (see above)\n";
        exit_code_ = kBadInput;
    } else if (!s.on_snapshot) {
        keep_good_copy();
    }

    s.watch = std::make_unique<ShaderWatch>(shader_dir_);
    refresh_documents(s.editor, shader_dir_);
    if (s.on_snapshot) {
        // Straight to the first error, in the shader editor.
        s.errors = s.start_errors;
        set_marks(s.editor, s.start_errors);
        s.show_editor = true;
        std::string e;
        if (!s.start_errors.empty()) show_document(s.editor, s.start_errors.front().file, s.start_errors.front().line, e);
        s.editor.messages = {"These shaders do not build: furlab is drawing with their last good copy until "
                             "they do. Fix and save (Ctrl+S)."};
    }
    if (!opts_.edit.empty()) {
        // A name in the shader folder, or a path to one of its files.
        const std::string& edit = opts_.edit;
        std::string e;
        int index = show_document(s.editor, (shader_dir_ / edit).string(), 0, e);
        if (index < 0 && e.empty()) index = show_document(s.editor, edit, 0, e);
        if (index >= 0) s.show_editor = true;
        else if (!e.empty()) err_ << "furlab: --edit: " << e << "\n";
        else err_ << "furlab: --edit: " << edit << " is not a shader file of " << shader_dir_.string() << "\n";
    }
}

// The program's own shaders (found by default, not named with --shaders or
// FURLAB_SHADERS) are never written: the first save copies them to the artist's
// folder and moves the editor onto the copy, saying so once.
bool Editor::shaders_editable(std::string& error) {
    const char* env = std::getenv("FURLAB_SHADERS");
    if (!opts_.cli.shader_dir.empty() || (env && *env) || !is_shipped_shader_dir(shader_dir_)) return true;
    const std::optional<std::filesystem::path> copy = copy_shader_folder(shader_dir_, user_shader_root(), error);
    if (!copy) return false;
    use_shader_dir(*copy);
    const std::string text = "your shader edits go to a copy of the shaders: " + copy->string() +
                             " (View > Use shipped shaders goes back)";
    say(text, copy->string(), 12.0);
    err_ << "furlab: " << text << "\n";
    test_event("shaders copied to " + copy->string());
    return true;
}

void Editor::use_shader_dir(const std::filesystem::path& dir) {
    Shaders& s = shaders_;
    // The open documents keep their text and edits; they now read from and save to
    // the same names in `dir`.
    for (ShaderDocument& d : s.editor.docs) d.path = (dir / d.name).string();
    shader_dir_ = dir;
    s.watch = std::make_unique<ShaderWatch>(dir);
    refresh_documents(s.editor, dir);
    if (!config_.empty()) s.snapshot = shader_snapshot_dir(config_, dir);
    s.reload_now = true;
    s.pending.event = glfwGetTime();
    s.pending.from_save = false;
    test_event("shader folder " + dir.string());
}

void Editor::keep_good_copy() {
    std::string e;
    if (!shaders_.snapshot.empty() && !save_shader_snapshot(shader_dir_, shaders_.snapshot, e))
        err_ << "furlab: warning: no last good copy of the shaders kept: " << e << "\n";
}

void Editor::update_shaders(double now) {
    Shaders& s = shaders_;
    // The in-app shader editor: its save goes through the same reload as a save from
    // another editor, and marks the file as seen so it reloads once.
    s.reload_now = false;
    if (s.show_editor) {
        place_next_window("Shader editor");
        ShaderEditorAction act = draw_shader_editor(s.editor, asked_.save_shortcut, &s.show_editor);
        std::string e;
        ShaderDocument* doc = act.doc >= 0 ? &s.editor.docs[static_cast<size_t>(act.doc)] : nullptr;
        switch (act.kind) {
        case ShaderEditorAction::open:
            s.editor.messages.clear();
            if (!open_document(*doc, e)) s.editor.messages = {"not opened: " + e};
            break;
        case ShaderEditorAction::save:
            if (!shaders_editable(e)) {
                s.editor.messages = {"not saved (the shipped shaders are never written): " + e};
                break;
            }
            doc = &s.editor.docs[static_cast<size_t>(act.doc)];  // its path may have moved to the copy
            if (save_document(*doc, s.watch.get(), e)) {
                s.editor.messages = {"saved " + doc->name};
                s.reload_now = true;
                s.pending.event = now;
                s.pending.from_save = true;
                test_event("saved " + doc->path);
            } else {
                s.editor.messages = {"not saved (the file on disk is unchanged): " + e};
            }
            break;
        case ShaderEditorAction::revert:
            s.editor.messages = {revert_document(*doc, e) ? "reverted to " + doc->path : "not reverted: " + e};
            break;
        case ShaderEditorAction::take_disk:
            doc->text = doc->disk = *doc->disk_changed;
            doc->disk_changed.reset();
            break;
        case ShaderEditorAction::keep_mine:
            doc->disk = *doc->disk_changed;
            doc->disk_changed.reset();
            break;
        case ShaderEditorAction::none: break;
        }
    }
    if (!s.switch_to.empty()) {
        use_shader_dir(s.switch_to);
        s.switch_to.clear();
        say("drawing with the shaders in " + shader_dir_.string(), shader_dir_.string());
    }
    if (opts_.test_events) {
        if (s.editor.text_active != told_.text_active) {
            told_.text_active = s.editor.text_active;
            test_event(told_.text_active ? "shader editor focused" : "shader editor unfocused");
        }
        for (const ShaderDocument& d : s.editor.docs) {
            const bool was = told_.unsaved_shaders.count(d.name) > 0;
            if (d.dirty() == was) continue;
            if (d.dirty()) told_.unsaved_shaders.insert(d.name);
            else told_.unsaved_shaders.erase(d.name);
            test_event("shader " + d.name + (d.dirty() ? " has unsaved edits" : " has no unsaved edits"));
        }
    }
    // A shader file saved by another editor: the open document follows it (or asks,
    // when it has unsaved edits), then the shaders rebuild.
    for (const std::filesystem::path& changed : s.watch->poll(now)) {
        document_changed_on_disk(s.editor, changed);
        if (!s.reload_now) {
            s.reload_now = true;
            s.pending.event = s.watch->last_event_time();
            s.pending.from_save = false;
        }
    }
    if (s.reload_now) reload_shaders();
    // The shader editor lists the errors itself; otherwise they get a window.
    if (!s.errors.empty() && !s.show_editor) draw_shader_errors();
}

// A file that does not compile keeps the last good programs and shows its file:line
// messages (and marks them in the shader editor) until it is fixed.
void Editor::reload_shaders() {
    Shaders& s = shaders_;
    s.pending.detected = glfwGetTime();
    ReloadResult r = reload_shader_dir(*renderer_, params_, shader_dir_);
    preview_.drawn.valid = false;
    s.errors = r.diagnostics;
    set_marks(s.editor, r.diagnostics);
    for (const std::string& e : r.errors) err_ << e << "\n";
    if (r.ok) keep_good_copy();
    s.pending.validate_ms = r.validate_ms;
    s.pending.build_ms = r.build_ms;
    if (!r.ok) s.pending.event = -1;
    say(r.ok ? "shaders reloaded" : "shaders not reloaded: see the errors");
    if (s.pending.from_save) {
        const size_t n = r.diagnostics.size();
        if (s.editor.messages.empty()) s.editor.messages.emplace_back("saved");
        s.editor.messages.back() += r.ok ? "; the shaders rebuilt with it"
                                         : "; it does not build (" + std::to_string(n) +
                                               (n == 1 ? " problem" : " problems") +
                                               ", marked below): the last good shaders keep drawing";
    }
}

void Editor::draw_shader_errors() {
    Shaders& s = shaders_;
    ImGui::SetNextWindowPos(ImVec2(10.0f, static_cast<float>(fb_h_) - 170.0f), ImGuiCond_FirstUseEver);
    ImGui::Begin("Shader errors", nullptr, ImGuiWindowFlags_NoFocusOnAppearing);
    ImGui::TextDisabled("The last good shaders keep drawing until these are fixed. Click one to edit it.");
    for (size_t i = 0; i < s.errors.size(); ++i) {
        const ShaderDiagnostic& d = s.errors[i];
        const std::string label = d.to_string() + "##err" + std::to_string(i);
        ImGui::PushTextWrapPos(0.0f);
        if (ImGui::Selectable(label.c_str())) {
            std::string e;
            if (show_document(s.editor, d.file, d.line, e) >= 0) {
                s.show_editor = true;
                ImGui::SetWindowFocus("Shader editor");
            } else if (!e.empty()) {
                s.show_editor = true;
                s.editor.messages = {"not opened: " + e};
            }
        }
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
}

// After the swap: from the save (or the file event) to this frame, drawn with the
// new programs, on screen; split into its parts.
void Editor::report_reload() {
    PendingReload& p = shaders_.pending;
    if (p.event < 0) return;
    glFinish();
    const double done = glfwGetTime();
    const double total = (done - p.event) * 1000.0;
    const double waited = (p.detected - p.event) * 1000.0;
    const double frame_ms = total - waited - p.validate_ms - p.build_ms;
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "shaders reloaded: %.0f ms from %s to the first frame (until picked up %.0f, "
                  "glslang %.0f, GL build %.0f, the frame with them %.0f)",
                  total, p.from_save ? "the save" : "the file event", waited, p.validate_ms, p.build_ms, frame_ms);
    say(buf);
    err_ << buf << "\n";
    p.event = -1;
}

}  // namespace furlab::cli
