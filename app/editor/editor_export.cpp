// editor_export.cpp: the Editor's turntable export (View > Export turntable...,
// Ctrl+E). The dialog (ui/export_dialog.hpp) asks for the clip; its settings are
// checked (export_settings.hpp) before anything is drawn; the export is the command
// line's own frame loop (cli::FrameExporter), run a slice at a time between UI
// frames: as many frames as fit in a thirtieth of a second, at least one, into the
// export's own target at the clip's size, so the window keeps answering and the
// progress bar moves. The clip is what the view shows: the view's camera (centred)
// and the model's pose, the turntable's turn so far folded into the look's
// model_rotation, so that the command line the dialog offers (export_command) draws
// the same frames; the view itself is not touched. While the dialog is open it shows
// the clip's first frame, drawn again when the look, the view or the size changes.
// Cancel drops the job: a WebP is only written (atomically) at the end, and each PNG
// written is whole. Not the dialog's drawing (ui/), nor the frames (frame_export).
#include "app/editor/editor.hpp"

#include "app/editor/export_settings.hpp"
#include "geometry/orientation.hpp"
#include "renderer/shader_files.hpp"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace furlab::cli {

namespace {
constexpr double kSliceSeconds = 1.0 / 30.0;  // of export per UI frame, past the first frame of a slice

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

// The look the clip draws: the turntable's turn so far (view_.model, a turn about the
// scene's up axis) folded into model_rotation, so the clip's pose is the view's.
Look Editor::export_look() const {
    Look look = params_;
    look.scene.animation_time = static_cast<float>(motion_.timeline.position);  // the clip plays on from here
    const glm::mat4 turned = view_.model * model_orientation(UpAxis::y, "", params_.scene.model_rotation);
    if (view_.model != glm::mat4(1.0f)) look.scene.model_rotation = rotation_degrees(turned);
    return look;
}

// The --shaders of the command line: none for the program's own folder.
std::string Editor::export_shader_dir() const {
    return is_shipped_shader_dir(shader_dir_) ? std::string() : shader_dir_.string();
}

// The view's camera, centred: the model in the middle of the clip, not beside where
// the panels are.
Camera Editor::export_camera() const {
    Camera c = view_.camera;
    c.shift = glm::vec2(0.0f);
    return c;
}

// While the dialog asks: the command line of its settings, and the first frame
// (the clip's aspect in the dialog's 240x180 box), drawn when something it shows changed.
void Editor::update_export_preview() {
    Export& x = export_;
    ExportKind kind{};
    std::string message;
    const auto settings = export_settings_from(x.dialog, kind, message);
    const Look look = export_look();
    const Camera camera = export_camera();
    bool left_out = false;
    x.dialog.command = settings ? export_command(*settings, look, camera, x.dialog.width, x.dialog.height,
                                                 export_shader_dir(), left_out)
                                : std::string();
    x.dialog.command_note = left_out ? "(the shaders' own parameters are not on it: they are drawn at their defaults)"
                                     : "";
    if (groom_.doc.dirty())
        x.dialog.command_note += std::string(x.dialog.command_note.empty() ? "" : " ") +
                                 "(your unsaved strokes are not on it: save the look first)";
    if (x.dialog.width < 1 || x.dialog.height < 1 || x.dialog.width > kMaxExportSize ||
        x.dialog.height > kMaxExportSize || !look_model_loading().empty())
        return;
    // The clip's aspect, fitted in the dialog's box.
    const float bw = ExportDialogState::kFirstFrameWidth, bh = ExportDialogState::kFirstFrameHeight;
    const float k = std::min(bw / static_cast<float>(x.dialog.width), bh / static_cast<float>(x.dialog.height));
    const int w = std::max(4, static_cast<int>(std::lround(x.dialog.width * k)));
    const int h = std::max(4, static_cast<int>(std::lround(x.dialog.height * k)));
    auto& f = x.first;
    const Look painted = painted_look(look);  // the strokes as painted, saved or not
    if (f.valid && exactly_equal(painted, f.look) && camera == f.camera && f.width == w && f.height == h &&
        f.groom == groom_.doc.revision())
        return;
    std::string error;
    if (!f.target.create(w, h, error)) return;
    assets_.prepare(painted, nullptr, nullptr, false);
    renderer_->draw(painted, camera, 0.0, f.target);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w_, fb_h_);
    f.look = painted;
    f.groom = groom_.doc.revision();
    f.camera = camera;
    f.width = w;
    f.height = h;
    f.valid = true;
    x.dialog.first_frame = {reinterpret_cast<ImTextureID>(static_cast<intptr_t>(f.target.color_texture())), w, h};
    test_event("export first frame " + std::to_string(w) + "x" + std::to_string(h));
}

void Editor::update_export() {
    Export& x = export_;
    if (asked_.export_dialog && !x.dialog.open) open_export_dialog();
    if (x.dialog.open && !x.job) update_export_preview();
    step_export();
    switch (draw_export_dialog(x.dialog)) {
    case ExportDialogChoice::start: start_export(); break;
    case ExportDialogChoice::cancel: end_export("cancelled"); break;
    case ExportDialogChoice::close: test_event("export dialog closed"); break;
    case ExportDialogChoice::none: break;
    }
    tell_export();
}

void Editor::open_export_dialog() {
    ExportDialogState& d = export_.dialog;
    if (!export_.opened_once) {  // the preview's size and a name of the look's
        export_.opened_once = true;
        if (fb_w_ > 0 && fb_h_ > 0) {
            d.width = fb_w_;
            d.height = fb_h_;
        }
        std::snprintf(d.path, sizeof d.path, "%s", default_export_path(presets_.current_path, d.format, export_.folder).c_str());
    }
    d.open = true;
    d.message.clear();
    test_event("export dialog open");
}

void Editor::start_export() {
    Export& x = export_;
    ExportKind kind{};
    std::string message;
    const auto settings = export_settings_from(x.dialog, kind, message);
    if (settings && !x.target.create(x.dialog.width, x.dialog.height, message))
        message = "no target at " + std::to_string(x.dialog.width) + "x" + std::to_string(x.dialog.height) + ": " +
                  message;
    // The look's mesh still importing: the clip would show the sphere drawn meanwhile.
    if (message.empty() && !look_model_loading().empty())
        message = look_model_loading() + " is still loading: export once it is drawn";
    if (!message.empty()) {
        x.dialog.message = message;
        test_event("export refused: " + message);
        return;
    }
    // The view's camera and pose, from frame 0 of the clip's time, as `furlab render` is.
    x.camera = export_camera();
    const Look look = export_look();
    x.job = std::make_unique<FrameExporter>(*settings, kind, painted_look(look), 0.0, x.dialog.width, x.dialog.height);
    bool left_out = false;
    x.command = export_command(*settings, look, x.camera, x.dialog.width, x.dialog.height, export_shader_dir(),
                               left_out);
    test_event("export command " + x.command);
    x.start = std::chrono::steady_clock::now();
    x.dialog.message.clear();
    x.dialog.progress = {true, 0.0f, progress_text(0, settings->frames, 0.0)};
    test_event("export started " + settings->out);
    // The next session's dialog starts in this folder.
    std::error_code ec;
    export_.folder =
        std::filesystem::absolute(std::filesystem::path(settings->out).parent_path(), ec).lexically_normal().string();
}

void Editor::step_export() {
    Export& x = export_;
    if (!x.job) return;
    const auto slice = std::chrono::steady_clock::now();
    std::string error;
    do {
        if (!x.job->step(*renderer_, x.camera, x.target, error)) {
            end_export("failed: " + error);
            break;
        }
        test_event("export progress " + std::to_string(x.job->done()) + "/" + std::to_string(x.job->total()));
    } while (!x.job->all_drawn() && seconds_since(slice) < kSliceSeconds);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w_, fb_h_);
    if (!x.job) return;
    const double elapsed = seconds_since(x.start);
    x.dialog.progress.fraction = static_cast<float>(x.job->done()) / static_cast<float>(x.job->total());
    x.dialog.progress.text = progress_text(x.job->done(), x.job->total(), elapsed);
    if (!x.job->all_drawn()) return;
    std::string written;
    if (!x.job->finish(written, error)) {
        end_export("failed: " + error);
        return;
    }
    const int frames = x.job->total();
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.2f frames/s", frames / (elapsed > 0 ? elapsed : 1e-9));
    // The status line names files by name; the full path is its tooltip.
    const std::filesystem::path first(written.substr(0, written.find(" .. ")));
    std::string name = first.filename().string();
    if (const size_t dots = written.find(" .. "); dots != std::string::npos)
        name += " .. " + std::filesystem::path(written.substr(dots + 4)).filename().string();
    say("exported " + name + " (" + std::to_string(frames) + " frames)", written, 6.0);
    err_ << "furlab: exported " << written << " (" << frames << " frames, " << x.dialog.width << "x"
         << x.dialog.height << ", " << rate << "); the same frames from the command line:\n  " << x.command << "\n";
    test_event("export done " + written + " (" + std::to_string(frames) + " frames, " + rate + ")");
    x.job.reset();
    x.dialog.progress = {};
    x.dialog.open = false;  // done: the dialog closes and the status line says so
}

// Cancelled or failed: the job goes, with its unwritten WebP; the PNGs it wrote are
// whole files. The dialog stays open, saying what happened.
void Editor::end_export(const std::string& why) {
    Export& x = export_;
    if (!x.job) return;
    const int done = x.job->done(), total = x.job->total();
    const bool webp = x.dialog.format == ExportFormat::webp;
    x.job.reset();
    x.dialog.progress = {};
    x.dialog.message = "export " + why + " after " + std::to_string(done) + " of " + std::to_string(total) +
                       " frames" + (webp ? "; no .webp written" : "; the PNGs written are complete");
    err_ << "furlab: " << x.dialog.message << "\n";
    test_event("export " + why.substr(0, why.find(':')));
}

// --test-events: where the dialog's widgets are, when they move (or appear).
void Editor::tell_export() {
    Export& x = export_;
    if (!opts_.test_events) return;
    std::string line;
    char buf[96];
    for (const auto& [name, r] : x.dialog.rects) {
        std::snprintf(buf, sizeof buf, " %s %.0f %.0f", name.c_str(), r.center().x, r.center().y);
        line += buf;
    }
    if (line == told_.export_widgets) return;
    told_.export_widgets = line;
    if (!line.empty()) test_event("export widgets" + line);
}

}  // namespace furlab::cli
