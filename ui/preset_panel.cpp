// preset_panel.cpp: the preset panel and its dialogs (see header).
#include "ui/preset_panel.hpp"

#include "ui/window_keep.hpp"

#include <imgui.h>

#include <cstdio>
#include <filesystem>

namespace furlab {

namespace {
constexpr const char* kDiscardPopup = "Discard unsaved changes?";
constexpr const char* kNamePopup = "Save the look as";
constexpr const char* kDeletePopup = "Delete the preset?";
constexpr float kWrap = 420.0f;  // dialog text width: the dialogs are sized to it

void set_name(PresetPanelState& s, const std::string& name) {
    std::snprintf(s.name, sizeof s.name, "%s", name == "untitled" ? "" : name.c_str());
}

// The name field of a dialog; true when Enter was pressed in it.
bool name_field(PresetPanelState& s) {
    ImGui::SetNextItemWidth(260.0f);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    return ImGui::InputTextWithHint("##name", "name", s.name, sizeof s.name, ImGuiInputTextFlags_EnterReturnsTrue);
}

void path_tooltip(const std::string& path) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
}

// What a preset looks like, then what it is; the file is a detail, in grey.
void entry_tooltip(const PresetPanelState& s, const PresetEntry& e) {
    constexpr float kWidth = 240.0f;  // the thumbnail's width, and the text's
    ImGui::BeginTooltip();
    if (auto t = s.thumbnails.find(e.thumbnail); t != s.thumbnails.end() && t->second.width > 0)
        ImGui::Image(t->second.texture, ImVec2(kWidth, kWidth * t->second.height / t->second.width));
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + kWidth);
    if (!e.description.empty()) ImGui::TextUnformatted(e.description.c_str());
    else ImGui::TextDisabled("no description");
    // Grey, at the font's own size: the built-in pixel font loses its dots and
    // dashes when scaled down.
    ImGui::TextDisabled("%s", e.path.c_str());
    if (!e.library) ImGui::TextDisabled("right-click: rename or delete");
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

// The right-click menu of one of the artist's own presets.
void entry_menu(PresetPanelState& s, const PresetEntry& e, PresetAction& action) {
    if (!ImGui::BeginPopupContextItem(("preset-menu-" + e.path).c_str())) return;
    if (s.renaming != e.path) {
        s.renaming = e.path;
        set_name(s, e.name);
    }
    ImGui::TextUnformatted("Rename to");
    const bool enter = name_field(s);
    ImGui::SameLine();
    if ((ImGui::Button("Rename") || enter) && s.name[0]) {
        action = {PresetAction::rename, e.path, s.name};
        ImGui::CloseCurrentPopup();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Delete...")) s.pending_delete = e.path;
    ImGui::EndPopup();
}

void discard_dialog(PresetPanelState& s, PresetAction& action) {
    if (!s.pending_load.empty() && !ImGui::IsPopupOpen(kDiscardPopup)) {
        ImGui::OpenPopup(kDiscardPopup);
        set_name(s, s.current_name);
    }
    if (!ImGui::BeginPopupModal(kDiscardPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::PushTextWrapPos(kWrap);
    ImGui::Text("The look has unsaved changes. Load %s anyway?", file_name_of(s.pending_load).c_str());
    ImGui::PopTextWrapPos();
    path_tooltip(s.pending_load);
    const bool untitled = s.current_path.empty();
    if (untitled) {
        ImGui::TextUnformatted("To save it first, name it:");
        name_field(s);
    }
    bool done = false;
    if (ImGui::Button("Save first") && (!untitled || s.name[0])) {
        action = {PresetAction::save_then_load, s.pending_load, untitled ? s.name : ""};
        done = true;
    }
    s.rects["save_first"] = WidgetRect::of_last_item();
    ImGui::SameLine();
    if (ImGui::Button("Discard and load")) {
        action = {PresetAction::load, s.pending_load, {}};
        done = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Keep editing") || escape_pressed()) done = true;
    if (done) {
        s.pending_load.clear();
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void name_dialog(PresetPanelState& s, PresetAction& action) {
    if (s.asking_name && !ImGui::IsPopupOpen(kNamePopup)) {
        ImGui::OpenPopup(kNamePopup);
        set_name(s, s.current_name);
    }
    if (!ImGui::BeginPopupModal(kNamePopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted("The look has no preset file yet. Name it:");
    const bool enter = name_field(s);
    bool done = false;
    if ((ImGui::Button("Save") || enter) && s.name[0]) {
        action = {PresetAction::save_as, {}, s.name};
        done = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape_pressed()) done = true;
    if (done) {
        s.asking_name = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void delete_dialog(PresetPanelState& s, PresetAction& action) {
    if (!s.pending_delete.empty() && !ImGui::IsPopupOpen(kDeletePopup)) ImGui::OpenPopup(kDeletePopup);
    if (!ImGui::BeginPopupModal(kDeletePopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("Delete %s? This cannot be undone.", file_name_of(s.pending_delete).c_str());
    path_tooltip(s.pending_delete);
    bool done = false;
    if (ImGui::Button("Delete")) {
        action = {PresetAction::remove, s.pending_delete, {}};
        done = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape_pressed()) done = true;
    if (done) {
        s.pending_delete.clear();
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}
}  // namespace

std::string file_name_of(const std::string& path) { return std::filesystem::path(path).filename().string(); }

PresetAction request_load(PresetPanelState& s, const std::string& path) {
    if (!s.unsaved) return {PresetAction::load, path, {}};
    s.pending_load = path;
    return {};
}

PresetAction draw_preset_panel(PresetPanelState& s) {
    PresetAction action;
    s.rects.clear();
    ImGui::Text("%s%s", s.current_name.c_str(), s.unsaved ? "  (unsaved changes)" : "");
    if (!s.current_path.empty()) path_tooltip(s.current_path);
    if (ImGui::Button("Save")) {
        if (s.current_path.empty()) s.asking_name = true;
        else action = {PresetAction::save, {}, s.current_name};
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(140);
    ImGui::InputTextWithHint("##save-as-name", "new name", s.save_as_name, sizeof s.save_as_name);
    s.rects["save_as_name"] = WidgetRect::of_last_item();
    ImGui::SameLine();
    if (ImGui::Button("Save As") && s.save_as_name[0]) action = {PresetAction::save_as, {}, s.save_as_name};
    s.rects["save_as"] = WidgetRect::of_last_item();
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::InputTextWithHint("##description", "description (shown in the tooltip)",
                             s.description, sizeof s.description);
    s.rects["description"] = WidgetRect::of_last_item();
    if (ImGui::Button("Copy look")) action = {PresetAction::copy, {}, {}};
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Copy the look to the clipboard as preset JSON, to paste in a chat");
    ImGui::SameLine();
    if (ImGui::Button("Paste look")) action = {PresetAction::paste, {}, {}};
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Load preset JSON from the clipboard");
    ImGui::SameLine();
    ImGui::TextUnformatted("or drop a .json file");

    s.hovered.clear();
    for (const char* section : {"Library", "Yours"}) {
        const bool library = section[0] == 'L';
        ImGui::TextUnformatted(section);
        if (s.scanning) {
            ImGui::TextDisabled("  scanning...");
            continue;
        }
        bool any = false;
        for (const PresetEntry& e : s.entries) {
            if (e.library != library) continue;
            any = true;
            if (ImGui::Selectable((e.name + "##" + e.path).c_str(), e.path == s.current_path)) {
                PresetAction a = request_load(s, e.path);
                if (a.kind != PresetAction::none) action = a;
            }
            s.rects[e.path] = WidgetRect::of_last_item();
            if (ImGui::IsItemHovered()) {
                s.hovered = e.path;
                entry_tooltip(s, e);
            }
            if (!library) entry_menu(s, e, action);
        }
        if (!any) ImGui::TextDisabled("  (none yet)");
    }
    discard_dialog(s, action);
    name_dialog(s, action);
    delete_dialog(s, action);
    return action;
}

}  // namespace furlab
