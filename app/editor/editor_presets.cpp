// editor_presets.cpp: the Editor's side of the preset panel: the listing at start,
// the preset named on the command line, and the panel's actions (load, paste, copy,
// save, save as). Loading is one undo step; a failure changes nothing and says why. A
// library preset is never saved over: Save becomes Save As. Where presets live is
// presets/preset_library.hpp's; the panel itself is ui/preset_panel.hpp's.
#include "app/editor/editor.hpp"

#include "presets/preset_library.hpp"

#include <imgui.h>

namespace furlab::cli {

void Editor::start_presets() {
    presets_.entries = scan_presets();
    if (opts_.cli.preset.empty()) return;
    // The marker then shows the --set changes on top of the preset.
    PresetLoad l = load_preset_file(opts_.cli.preset);
    presets_.current_name = l.preset.name.empty() ? "untitled" : l.preset.name;
    presets_.current_path = is_library_preset(opts_.cli.preset) ? "" : opts_.cli.preset;
    if (l.ok) saved_params_ = l.preset.params;
}

void Editor::take_preset(const PresetLoad& l, const std::string& path, bool user_file) {
    presets_.messages = l.warnings;
    presets_.messages.insert(presets_.messages.end(), l.errors.begin(), l.errors.end());
    if (!l.ok) return;
    history_.record(params_, l.preset.params);
    params_ = l.preset.params;
    panel_.committed = params_;
    saved_params_ = params_;
    presets_.current_name = l.preset.name.empty() ? "untitled" : l.preset.name;
    presets_.current_path = user_file ? path : "";
    if (presets_.messages.empty()) presets_.messages.push_back("loaded " + path);
}

void Editor::save_preset_to(const std::string& path, const std::string& name) {
    std::string e;
    Preset p{name, "", params_};
    if (save_preset_file(path, p, e)) {
        saved_params_ = params_;
        presets_.current_name = name;
        presets_.current_path = path;
        presets_.messages = {"saved " + path};
        presets_.entries = scan_presets();
    } else {
        presets_.messages = {"not saved: " + e};
    }
}

void Editor::update_presets(PresetAction action) {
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
        ImGui::SetClipboardText(preset_to_json(Preset{presets_.current_name, "", params_}).c_str());
        presets_.messages = {"copied the look to the clipboard"};
        break;
    case PresetAction::save: save_preset_to(presets_.current_path, presets_.current_name); break;
    case PresetAction::save_as: {
        std::filesystem::path dir = user_preset_dir();
        std::error_code ec;
        if (dir.empty() || (std::filesystem::create_directories(dir, ec), ec)) {
            presets_.messages = {"not saved: no folder for your presets (" + dir.string() + ")"};
            break;
        }
        save_preset_to((dir / (slug(action.name) + ".json")).string(), action.name);
        break;
    }
    case PresetAction::none: break;
    }
}

}  // namespace furlab::cli
