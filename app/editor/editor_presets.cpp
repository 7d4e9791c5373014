// editor_presets.cpp: the Editor's side of the preset panel: the preset named on the
// command line, and the panel's actions (load, paste, copy, save, save as, save then
// load, rename and delete of the artist's own presets, their thumbnails with them).
// The listing and the thumbnails' textures are editor_preset_list.cpp's.
// Loading is one undo step; a failure changes nothing and says why. A library preset
// is never saved over: Save becomes Save As. What happened is said in the status line
// (files by name, the full path in its tooltip) and on stderr. A preset that reads
// files outside its folder (absolute or ../ paths; one pasted or dropped on the window
// may come from anyone) names them first, in a warning later messages do not cover.
// Where presets live is presets/preset_library.hpp's; the panel itself is
// ui/preset_panel.hpp's.
#include "app/editor/editor.hpp"

#include "io/printable.hpp"
#include "live/shader_folders.hpp"

#include <cstdio>
#include "presets/preset_library.hpp"

#include <imgui.h>

namespace furlab::cli {

namespace {
std::string joined(const std::vector<std::string>& lines) {
    std::string all;
    for (const std::string& l : lines) all += (all.empty() ? "" : "; ") + l;
    return all;
}
}  // namespace

void Editor::start_presets() {
    scan_preset_list();
    if (opts_.cli.preset.empty()) return;
    // The marker then shows the --set changes on top of the preset.
    PresetLoad l = load_preset_file(opts_.cli.preset);
    presets_.current_name = l.preset.name.empty() ? "untitled" : l.preset.name;
    presets_.current_path = is_library_preset(opts_.cli.preset) ? "" : opts_.cli.preset;
    if (l.ok) saved_params_ = l.preset.params;
}

void Editor::take_preset(const PresetLoad& l, const std::string& path, bool user_file) {
    std::vector<std::string> notes = l.warnings;
    notes.insert(notes.end(), l.errors.begin(), l.errors.end());
    const std::string shown = path == "the clipboard" ? path : file_name_of(path);
    // The status line leaves out the warnings about files outside the preset's folder:
    // its warning below names them all, in one place; stderr has every line.
    std::vector<std::string> said;
    for (const std::string& n : notes) {
        bool outside = false;
        for (const OutsidePath& o : l.outside) outside |= n.ends_with(leaving_path_warning(o));
        if (!outside) said.push_back(n);
    }
    if (!notes.empty()) err_ << "furlab: " << printable(path) << ": " << printable(joined(notes)) << "\n";
    if (!said.empty()) say((l.ok ? "loaded " + shown + ": " : "not loaded " + shown + ": ") + joined(said), path, 10.0);
    if (!l.ok) return;
    // Said before the look is taken: its model starts importing this frame and its
    // maps are read when it is first drawn. Kept in front of the messages that follow.
    if (!l.outside.empty()) {
        const std::string note = leaving_paths_note(shown, l.outside);
        say_warning(note);
        test_event("preset reads outside its folder: " + note);
    }
    // The artist's model stays unless the preset brings its own (keeping_scene).
    const Look next = keeping_scene(l.preset.params, params_);
    history_.record(params_, next);
    params_ = next;
    panel_.committed = params_;
    saved_params_ = params_;
    groom_.model.clear();  // its painted maps are its own: the groom starts over from them
    presets_.current_name = l.preset.name.empty() ? "untitled" : l.preset.name;
    presets_.current_path = user_file ? path : "";
    std::snprintf(presets_.description, sizeof presets_.description, "%s", l.preset.description.c_str());
    if (said.empty()) say("loaded " + shown, path);
    // Made with other shaders than these: said, not switched (the artist's edits in
    // the shader editor belong to the folder in use).
    const std::string here = shader_folder_name(shader_dir_, user_shader_root());
    if (!l.preset.shaders.empty() && l.preset.shaders != here) {
        const bool there = shader_folder_exists(l.preset.shaders, user_shader_root());
        say_warning(shown + " was made with the shaders \"" + l.preset.shaders + "\"" +
                    (!there                             ? ", which are not here"
                     : l.preset.shaders == "shipped" ? " (View > Use shipped shaders)"
                                                     : " (View > Use my shaders: " + l.preset.shaders + ")") + "; drawing with \"" + here + "\"");
    }
    test_event("preset loaded " + shown);
}

bool Editor::save_preset_to(const std::string& path, const std::string& name) {
    std::string e;
    // The painted maps first, beside it: the preset names them.
    if (!save_groom_maps(path, e)) {
        say("not saved: " + e, path, 10.0);
        err_ << "furlab: not saved: " << printable(e) << "\n";
        return false;
    }
    Preset p{name, presets_.description, params_, shader_folder_name(shader_dir_, user_shader_root())};
    if (!save_preset_file(path, p, e)) {
        say("not saved: " + e, path, 10.0);
        err_ << "furlab: not saved: " << printable(e) << "\n";
        return false;
    }
    saved_params_ = params_;
    presets_.current_name = name;
    presets_.current_path = path;
    // The list shows it with its picture, as the library's presets have theirs.
    std::string thumb_error;
    const bool thumb = write_thumbnail(path, thumb_error);
    // A model or map outside the preset's folder cannot be written relative to it: the
    // preset then does not move with its folder, which the artist should know.
    std::string outside;
    for (const OutsidePath& o : outside_preset_paths(params_, path)) {
        const bool absolute = std::filesystem::path(o.path).is_absolute();
        outside += "; " + o.key + " path kept " +
                   (absolute ? "absolute: " : "as given: ") + file_name_of(o.path) + " is outside the preset's folder";
    }
    if (!outside.empty()) test_event("preset paths outside" + outside);
    say("saved " + file_name_of(path) + (thumb ? "" : " (no thumbnail: " + thumb_error + ")") + outside, path,
        outside.empty() ? 4.0 : 10.0);
    err_ << "furlab: saved " << printable(path) << (thumb ? "" : " (no thumbnail: " + printable(thumb_error) + ")") << "\n";
    test_event("preset saved " + path);
    scan_preset_list();
    return true;
}

// A new preset of the artist's: in their folder, named after its slug.
bool Editor::save_preset_as(const std::string& name) {
    std::filesystem::path dir = user_preset_dir();
    std::error_code ec;
    if (dir.empty() || (std::filesystem::create_directories(dir, ec), ec)) {
        say("not saved: no folder for your presets (" + dir.string() + ")", {}, 10.0);
        return false;
    }
    return save_preset_to((dir / (slug(name) + ".json")).string(), name);
}

bool Editor::save_look(const std::string& name) {
    return presets_.current_path.empty() ? save_preset_as(name) : save_preset_to(presets_.current_path, presets_.current_name);
}

void Editor::rename_preset(const std::string& path, const std::string& name) {
    PresetLoad l = load_preset_file(path);
    if (!l.ok) {
        say("not renamed: " + joined(l.errors), path, 10.0);
        return;
    }
    l.preset.name = name;
    const std::string to = (std::filesystem::path(path).parent_path() / (slug(name) + ".json")).string();
    if (to != path && std::filesystem::exists(to)) {
        say("not renamed: " + file_name_of(to) + " exists already", to, 10.0);
        return;
    }
    std::string e;
    if (!save_preset_file(to, l.preset, e)) {
        say("not renamed: " + e, path, 10.0);
        return;
    }
    std::error_code ec;
    if (to != path) {
        std::filesystem::remove(path, ec);
        // Its thumbnail goes with it (a failure leaves the preset without one).
        if (std::filesystem::exists(thumbnail_path(path), ec)) std::filesystem::rename(thumbnail_path(path), thumbnail_path(to), ec);
    }
    if (presets_.current_path == path) {
        presets_.current_path = to;
        presets_.current_name = name;
    }
    say("renamed " + file_name_of(path) + " to " + file_name_of(to), to);
    scan_preset_list();
}

void Editor::delete_preset(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::remove(path, ec)) {
        say("not deleted: " + (ec ? ec.message() : "no such file"), path, 10.0);
        return;
    }
    std::filesystem::remove(thumbnail_path(path), ec);  // with its thumbnail, if it has one
    // The look stays on screen; it no longer has a file to be saved to.
    if (presets_.current_path == path) presets_.current_path.clear();
    say("deleted " + file_name_of(path), path);
    scan_preset_list();
}

void Editor::update_presets(PresetAction action) {
    poll_preset_list();
    switch (action.kind) {
    case PresetAction::load:
        take_preset(load_preset_file(action.path, params_), action.path, !is_library_preset(action.path));
        break;
    case PresetAction::paste: {
        const char* text = ImGui::GetClipboardText();
        take_preset(parse_preset(text ? text : "", params_), "the clipboard", false);
        break;
    }
    case PresetAction::copy:
        // As Save writes it: with its description and the shader folder's name.
        ImGui::SetClipboardText(preset_to_json(Preset{presets_.current_name, presets_.description, params_,
                                                      shader_folder_name(shader_dir_, user_shader_root())})
                                    .c_str());
        say("copied the look to the clipboard");
        break;
    case PresetAction::save: save_preset_to(presets_.current_path, presets_.current_name); break;
    case PresetAction::save_as: save_preset_as(action.name); break;
    case PresetAction::save_then_load:
        if (save_look(action.name))
            take_preset(load_preset_file(action.path, params_), action.path, !is_library_preset(action.path));
        break;
    case PresetAction::rename: rename_preset(action.path, action.name); break;
    case PresetAction::remove: delete_preset(action.path); break;
    case PresetAction::none: break;
    }
}

}  // namespace furlab::cli
