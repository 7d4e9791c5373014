// editor_model.cpp: the artist's own models in the editor: the "Open model..." button
// beside the model choice and its browser (ui/file_browser.hpp), mesh files dropped
// on the window, and the import itself on a worker thread (import_mesh: assimp and
// the preparation, the slow part of a big mesh) with a progress bar and Cancel. The
// model on screen keeps drawing until the new mesh is ready; then it is uploaded here
// (GL, main thread) and becomes the look's model, one undoable edit. A file that does
// not load is one line in the status line, and the model stays. The model the look
// names at start (--model, --set model_path, a preset, the session, a restored
// autosave) loads the same way, the sphere drawn meanwhile, and is no edit: the look
// had it already. Also the maps' side of the model: a map field's browser
// (map_browser.hpp), its choice one edit, and View > Export UV layout. Not here: the
// import (geometry/mesh_import), the cache of uploaded meshes (the Renderer).
#include "app/editor/editor.hpp"

#include "params/param_parse.hpp"
#include "geometry/mesh_worker.hpp"

#include <imgui.h>

#include <cstdio>

namespace furlab::cli {

namespace fs = std::filesystem;

namespace {

std::string file_name(const std::string& path) { return fs::path(path).filename().string(); }

}  // namespace

void Editor::draw_model_controls() {
    Models& m = models_;
    if (ImGui::Button("Open model...")) {
        const bool file_model = params_.scene.model == furlab::Model::file;
        open_file_browser(m.browser, file_model ? fs::path(params_.scene.model_path).parent_path() : fs::path());
    }
    m.open_button = WidgetRect::of_last_item();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A mesh file of your own (OBJ, glTF, FBX, PLY, STL, Collada); or drop one on the window");
    if (ModelLoad* l = m.loading.get()) {
        char text[160];
        std::snprintf(text, sizeof text, "%s %.0f%%", file_name(l->path).c_str(), 100.0f * l->progress.load());
        ImGui::SameLine();
        ImGui::ProgressBar(l->progress.load(), ImVec2(-ImGui::GetFontSize() * 4.5f, 0.0f), text);
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) l->cancel = true;
        m.cancel_button = WidgetRect::of_last_item();
        const ImVec2 c = m.cancel_button.center();
        char buf[96];
        std::snprintf(buf, sizeof buf, "model cancel button at %.0f %.0f for load %d", c.x, c.y, told_.model_loads);
        if (told_.model_cancel != buf) test_event(told_.model_cancel = buf);
    }
    const ImVec2 c = m.open_button.center();
    char buf[96];
    std::snprintf(buf, sizeof buf, "model open button at %.0f %.0f", c.x, c.y);
    if (told_.model_open_button != buf) test_event(told_.model_open_button = buf);
    if (std::optional<std::string> chosen = draw_file_browser(m.browser)) start_model_load(*chosen);
    if (m.browser.open != told_.model_browser_open) {  // said once the frame with it (and the keyboard in its path box) is drawn
        told_.model_browser_open = m.browser.open;
        test_event(told_.model_browser_open ? "model browser open in " + m.browser.folder.string() : "model browser closed");
    }
}

// The look's model file when the renderer does not know it yet: imported on the
// worker (the renderer draws the sphere for it meanwhile) rather than on the next
// frame, which kept the window blank for a minute at a million triangles. At start-up,
// and every frame after the panel, the presets and undo have changed the look: a
// preset or an undo naming a mesh never loaded froze the editor for the import.
void Editor::start_look_model() {
    if (!renderer_ || params_.scene.model != furlab::Model::file || params_.scene.model_path.empty()) return;
    if (assets_.knows_model(params_.scene.model_path)) return;
    if (models_.loading && models_.loading->path == params_.scene.model_path) return;
    assets_.defer_model(params_.scene.model_path);
    start_model_load(params_.scene.model_path, true);
}

std::string Editor::look_model_loading() const {
    const ModelLoad* l = models_.loading.get();
    return l && l->startup && l->path == params_.scene.model_path ? file_name(l->path) : std::string();
}

void Editor::start_model_load(const std::string& path, bool startup) {
    Models& m = models_;
    if (m.loading) {  // the newer choice wins; the older one's result is dropped
        m.loading->cancel = true;
        // A start-up model not loaded: the sphere, said as for a file that failed.
        if (m.loading->startup) assets_.model_failed(m.loading->path, m.loading->path + ": loading cancelled");
        m.cancelled.push_back(std::move(m.loading));
    }
    auto l = std::make_unique<ModelLoad>();
    l->path = path;
    l->startup = startup;
    l->started = glfwGetTime();
    l->start_frame = frame_;
    ModelLoad* raw = l.get();
    l->worker = std::jthread([raw] {
        std::string error;
        try {
            // In the import worker process: a crash or a memory bomb ends that process,
            // not the editor, and a cancel kills it within a tenth of a second.
            std::optional<Mesh> mesh = import_mesh(raw->path, error, [raw](float f) {
                raw->progress = f;
                return !raw->cancel.load();
            }, &raw->details);
            // The silhouette adjacency too, here: on the main thread it froze the UI for
            // 30 s at a million triangles; only the upload is left for it.
            if (mesh && !raw->cancel.load()) raw->mesh = AssetCache::prepare_model(std::move(*mesh));
        } catch (const std::exception& e) {  // out of memory on a huge file: a message, not an abort
            raw->mesh.reset();
            error = raw->path + ": cannot be read as a mesh: " + e.what();
        }
        raw->error = std::move(error);
        raw->done = true;
    });
    m.loading = std::move(l);
    ++told_.model_loads;
    say("loading " + file_name(path) + "...", path, 600.0);
    test_event("model-loading " + file_name(path));
}

// Each frame, before the panel: a cancelled load is let go at once (its worker stops at
// its next progress report and is joined once done); a finished one is taken.
void Editor::update_model_load() {
    Models& m = models_;
    std::erase_if(m.cancelled, [](const std::unique_ptr<ModelLoad>& l) { return l->done.load(); });
    ModelLoad* l = m.loading.get();
    if (!l) return;
    if (l->cancel) {
        say("cancelled loading " + file_name(l->path) + (l->startup ? "; drawing the sphere" : "; the model stays"),
            l->path);
        test_event("model-cancelled " + file_name(l->path));
        if (l->startup) assets_.model_failed(l->path, l->path + ": loading cancelled");
        m.cancelled.push_back(std::move(m.loading));
        return;
    }
    if (!l->done) return;
    l->worker.join();
    const double import_s = glfwGetTime() - l->started;
    char timing[160];
    std::snprintf(timing, sizeof timing, " in %.2f s, %d frames drawn meanwhile", import_s, frame_ - l->start_frame);
    if (!l->mesh && l->startup) {  // said by the preview's note, as before: "FILE: ...; drawing the sphere"
        assets_.model_failed(l->path, l->error);
        preview_.drawn.valid = false;
        test_event("model-failed " + l->error);
        m.loading.reset();
        return;
    }
    if (!l->mesh) {
        say(l->error + "; the model stays", l->path, 10.0);
        err_ << "furlab: " << l->error << "\n";
        test_event("model-failed " + l->error);
        m.loading.reset();
        return;
    }
    const double t0 = glfwGetTime();
    const size_t triangles = l->mesh->mesh->indices.size() / 3;
    assets_.add_model(l->path, std::move(*l->mesh));
    {  // The GL upload now, on the thread of the context, so the first frame does not wait for it.
        Look uploading;
        uploading.scene.model = furlab::Model::file;
        uploading.scene.model_path = l->path;
        renderer_->mesh_for(uploading);
    }
    const double upload_ms = 1000.0 * (glfwGetTime() - t0);
    if (l->startup) {
        preview_.drawn.valid = false;  // the look is as it was; what it draws is not
        // Framed in this frame, before a restored session's camera (held until now) is put back.
        if (params_.scene.model == furlab::Model::file && params_.scene.model_path == l->path) asked_.reframe = true;
    } else {
        const Look before = params_;
        params_.scene.model = furlab::Model::file;
        params_.scene.model_path = l->path;
        history_.record(before, params_);
        panel_.committed = params_;
        view_.framed_model.clear();  // a new mesh is framed, even the same file read again
        remember_model(m.browser.recent, l->path);
        if (!config_.empty()) {
            std::string e;
            if (!save_recent_models(config_ / "recent_models.json", m.browser.recent, e))
                err_ << "furlab: warning: the recent models are not kept: " << e << "\n";
        }
    }
    const std::string name = file_name(l->path);
    char detail[160];
    std::snprintf(detail, sizeof detail, " (%zu triangles; upload %.0f ms)", triangles, upload_ms);
    std::string warned;
    for (const std::string& w : l->details.warnings) {
        err_ << "furlab: warning: " << w << "\n";
        warned += "; " + w;
    }
    say("loaded " + name + detail + warned, l->path, warned.empty() ? 4.0 : 10.0);
    test_event("model-loaded " + name + timing + detail);
    told_.model_loaded_at = glfwGetTime();
    m.loading.reset();
}

// After the swap of the first frame drawn with a newly loaded model.
void Editor::report_model_frame() {
    if (told_.model_loaded_at < 0) return;
    char buf[96];
    std::snprintf(buf, sizeof buf, "model first frame %.0f ms after the upload", 1000.0 * (glfwGetTime() - told_.model_loaded_at));
    test_event(buf);
    told_.model_loaded_at = -1;
}

void Editor::cancel_model_loads() {
    if (models_.loading) models_.loading->cancel = true;
    for (auto& l : models_.cancelled) l->cancel = true;
}

void Editor::update_map_browser() {
    // The field by its setting path: a coat's map is "coats.1.density_map" (the panel's key).
    auto coat_of = [this](const std::string& key, const FieldInfo*& f) {
        int coat = -1;
        std::string error;
        f = find_setting(params_, key, coat, error);
        return std::max(coat, 0);
    };
    if (!panel_.browse_field.empty()) {
        const FieldInfo* f = nullptr;
        const int coat = coat_of(panel_.browse_field, f);
        const std::string* current = f ? file_path_of(*f, params_, coat) : nullptr;
        const bool file_model = params_.scene.model == furlab::Model::file;
        map_browser_.open(panel_.browse_field, current ? *current : "", file_model ? params_.scene.model_path : "");
        panel_.browse_field.clear();
    }
    if (std::optional<std::string> chosen = map_browser_.draw([this](const std::string& e) { test_event(e); })) {
        // Set as if typed into the field: commit_edits makes it one undo step.
        const FieldInfo* f = nullptr;
        if (const int coat = coat_of(map_browser_.field(), f); f) {
            apply_value(params_, *f, *chosen, coat);
            say(chosen->empty() ? std::string(f->label) + ": no map" : std::string(f->label) + ": " + file_name(*chosen),
                *chosen);
        }
    }
    if (map_browser_.take_uv_layout_request()) {
        const std::string loading = look_model_loading();
        std::string e;
        if (!loading.empty()) {
            say(loading + " is still loading: export its UV layout once it is drawn");
        } else if (std::string path = write_uv_layout(renderer_->mesh_for(params_).mesh(), params_, export_.folder, e);
                   !path.empty()) {
            say("wrote the UV layout " + path, path, 8.0);
            test_event("uv layout written " + path);
        } else {
            say("the UV layout was not written: " + e, e, 8.0);
        }
    }
}

}  // namespace furlab::cli
