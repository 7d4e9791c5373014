// editor_session.cpp: nothing lost. At start the editor takes back the look, preset
// and camera of the last session (session.json, unless the command line names a look
// or this is a --screenshot run), and when the last session did not end cleanly it
// offers the look autosaved then (autosave.json). While an unsaved look changes it is
// autosaved every few seconds; a clean exit writes session.json and removes the
// autosave. A value those files hold that was refused when read (a camera at distance
// 0: the default camera instead) is said on stderr and in the status line. The file
// format and its checks are session_file.hpp's; the dialog ui/restore_dialog.hpp's.
#include "app/editor/editor.hpp"

#include "io/printable.hpp"

#include <ctime>

namespace furlab::cli {

Editor::SessionFiles Editor::session_files() const {
    if (config_.empty() || !opts_.screenshot.empty()) return {};
    return {config_ / "session.json", config_ / "autosave.json"};
}

void Editor::apply_session(const SessionState& s) {
    history_.record(params_, s.look);
    params_ = s.look;
    panel_.committed = params_;
    saved_params_ = s.saved;
    presets_.current_name = s.preset_name;
    presets_.current_path = s.preset_path;
    view_.pending_camera = s.camera;
    if (!s.export_folder.empty()) export_.folder = s.export_folder;
}

void Editor::start_session() {
    const SessionFiles f = session_files();
    if (f.session.empty()) return;
    std::string e;
    std::vector<std::string> warnings;  // values refused (a camera at distance 0), the rest taken
    const bool look_given = !opts_.cli.preset.empty() || !equal_as_saved(opts_.cli.params, default_params());
    if (!look_given) {
        if (std::optional<SessionState> s = load_session_file(f.session, e, warnings)) apply_session(*s);
        else if (!e.empty()) err_ << "furlab: warning: the last session is not restored: " << printable(e) << "\n";
    } else {
        // A look given on the command line replaces the session's, but the folder the
        // last export went to still comes back (apply_session takes it otherwise).
        std::vector<std::string> ignored;
        if (std::optional<SessionState> s = load_session_file(f.session, e, ignored)) export_.folder = s->export_folder;
        e.clear();
    }
    tell_file_warnings(warnings);
    warnings.clear();
    if (std::optional<SessionState> a = load_session_file(f.autosave, e, warnings)) {
        restore_.open = true;
        restore_.look_name = a->preset_name;
        char when[32] = "?";
        const std::time_t t = static_cast<std::time_t>(a->written_at);
        std::strftime(when, sizeof when, "%H:%M on %d %b", std::localtime(&t));
        restore_.when = when;
        restorable_ = std::move(a);
    } else if (!e.empty()) {
        err_ << "furlab: warning: the autosaved look cannot be offered: " << printable(e) << "\n";
    }
    tell_file_warnings(warnings);
}

// On stderr and in the status line: a start-up warning said only on stderr is missed
// by an artist who started furlab from a menu. As a warning, so that the start-up
// model's "loading ..." does not cover it at once.
void Editor::tell_file_warnings(const std::vector<std::string>& warnings) {
    if (warnings.empty()) return;
    std::string all;
    for (const std::string& w : warnings) {
        err_ << "furlab: warning: " << printable(w) << "\n";
        all += (all.empty() ? "" : "; ") + w;
    }
    say_warning(all);
}

SessionState Editor::session_state() const {
    SessionState s;
    s.look = params_;
    s.saved = saved_params_;
    s.preset_name = presets_.current_name;
    s.preset_path = presets_.current_path;
    s.camera = view_.camera;
    s.export_folder = export_.folder;
    s.written_at = static_cast<double>(std::time(nullptr));
    return s;
}

void Editor::update_session(double now) {
    const SessionFiles f = session_files();
    if (f.session.empty()) return;
    const bool offered = restore_.open;
    switch (draw_restore_dialog(restore_)) {
    case RestoreChoice::restore:
        apply_session(*restorable_);
        say("restored the look autosaved at " + restore_.when);
        test_event("look restored");
        start_look_model();
        break;
    case RestoreChoice::discard: {
        std::error_code ec;
        std::filesystem::remove(f.autosave, ec);
        break;
    }
    case RestoreChoice::later:
    case RestoreChoice::none: break;
    }
    if (offered && !told_.restore) {
        told_.restore = true;
        test_event("restore offered: " + restore_.look_name);
    }
    if (opts_.test_events && restore_.open && restore_.rects.count("restore")) {  // said again when it moves
        const ImVec2 c = restore_.rects["restore"].center();
        const std::string at = "restore dialog restore at " + std::to_string(static_cast<int>(c.x)) + " " +
                               std::to_string(static_cast<int>(c.y));
        if (told_.restore_button != at) test_event(told_.restore_button = at);
    }
    // The offer's file is not written over until the artist has answered.
    if (restore_.open) return;
    if (offered) restorable_.reset();
    // Unsaved strokes are unsaved changes: their maps are written beside the autosave.
    const uint64_t painted = groom_.doc.dirty() ? groom_.doc.revision() : 0;
    const Autosaver::Step step = autosave_.step(now, params_, saved_params_, painted);
    std::string e;
    std::error_code ec;
    SessionState state;
    if (step == Autosaver::write) state = session_state();
    if (step == Autosaver::write && (!autosave_groom_maps(state.look, f.autosave, e) || !save_session_file(f.autosave, state, e))) {
        say("not autosaved: " + e, {}, 10.0);
        err_ << "furlab: warning: not autosaved: " << printable(e) << "\n";
    } else if (step == Autosaver::write) {
        test_event("autosaved " + f.autosave.string());
    } else if (step == Autosaver::remove) {
        std::filesystem::remove(f.autosave, ec);
    }
    autosave_.done(step, now, params_, painted);
}

void Editor::end_session() {
    const SessionFiles f = session_files();
    if (f.session.empty()) return;
    std::string e;
    if (!save_session_file(f.session, session_state(), e))
        err_ << "furlab: warning: the session is not kept: " << printable(e) << "\n";
    // An offer not answered stays for the next start.
    std::error_code ec;
    if (!restorable_) std::filesystem::remove(f.autosave, ec);
}

}  // namespace furlab::cli
