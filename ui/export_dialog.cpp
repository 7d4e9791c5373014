// export_dialog.cpp: the turntable export dialog (see header).
#include "ui/export_dialog.hpp"

#include "ui/window_keep.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace furlab {

namespace {

constexpr const char* kPopup = "Export turntable";
constexpr const char* kPngTail = "-%03d.png";

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void record(ExportDialogState& s, const std::string& name) { s.rects[name] = WidgetRect::of_last_item(); }

// A field's label on the left, in one column, so that each field's rect (for tests
// and tools) is the field alone, without its label.
// The column starts past the longest label, whatever the font (a fixed column cut
// "frames per second" to "frames per secon").
void label(const char* text) {
    const float column = ImGui::CalcTextSize("frames per second").x + ImGui::GetStyle().ItemSpacing.x * 2.0f;
    ImGui::TextUnformatted(text);
    ImGui::SameLine(ImGui::GetStyle().WindowPadding.x + column);
}

// The fields, greyed out while an export runs (they are what it was started with).
void draw_fields(ExportDialogState& s) {
    const float w = ImGui::GetFontSize() * 7.0f;
    label("frames");
    ImGui::SetNextItemWidth(w);
    ImGui::InputInt("##frames", &s.frames, 0, 0);
    record(s, "frames");
    label("degrees of turn");
    ImGui::SetNextItemWidth(w);
    ImGui::InputFloat("##degrees", &s.degrees, 0, 0, "%.0f");
    record(s, "degrees");
    label("frames per second");
    ImGui::SetNextItemWidth(w);
    ImGui::InputFloat("##fps", &s.fps, 0, 0, "%.1f");
    record(s, "fps");
    label("size (pixels)");
    ImGui::SetNextItemWidth(w);
    ImGui::InputInt("##width", &s.width, 0, 0);
    record(s, "width");
    ImGui::SameLine();
    ImGui::TextUnformatted("x");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(w);
    ImGui::InputInt("##height", &s.height, 0, 0);
    record(s, "height");
    label("format");
    const ExportFormat before = s.format;
    if (ImGui::RadioButton("animated WebP", s.format == ExportFormat::webp)) s.format = ExportFormat::webp;
    record(s, "webp");
    ImGui::SameLine();
    if (ImGui::RadioButton("PNG sequence", s.format == ExportFormat::png_sequence))
        s.format = ExportFormat::png_sequence;
    record(s, "png");
    if (s.format != before)
        std::snprintf(s.path, sizeof s.path, "%s", path_for_format(s.path, s.format).c_str());
    label("file");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 26.0f);
    // Selected whole when clicked, as the number fields are: typing a new path then
    // replaces it (a second click places the cursor to edit part of it).
    ImGui::InputText("##path", s.path, sizeof s.path, ImGuiInputTextFlags_AutoSelectAll);
    record(s, "path");
    label("");
    ImGui::TextDisabled(s.format == ExportFormat::webp ? "one file, looping forever"
                                                       : "one PNG a frame: %%03d is the frame number");
}

}  // namespace

std::string path_for_format(const std::string& path, ExportFormat format) {
    std::string stem = path;
    if (ends_with(stem, ".webp")) stem.resize(stem.size() - 5);
    else if (ends_with(stem, kPngTail)) stem.resize(stem.size() - std::string(kPngTail).size());
    else if (ends_with(stem, ".png")) stem.resize(stem.size() - 4);
    return stem + (format == ExportFormat::webp ? ".webp" : kPngTail);
}

ExportDialogChoice draw_export_dialog(ExportDialogState& s) {
    ExportDialogChoice choice = ExportDialogChoice::none;
    s.rects.clear();
    if (!s.open && !ImGui::IsPopupOpen(kPopup)) return choice;
    if (s.open && !ImGui::IsPopupOpen(kPopup)) ImGui::OpenPopup(kPopup);
    const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return choice;
    if (!s.open) {  // closed by the app (the export is done)
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return choice;
    }
    const bool running = s.progress.running;
    // The first frame in a box of fixed size, so that the fields below stay where they
    // are while a size is typed (the frame's aspect changes with every digit).
    // Smaller in a small window, so that the dialog (and a refusal's line) stays inside
    // it: a dialog pushed back in by the window's edge moved under the pointer.
    const float fit = std::clamp((ImGui::GetIO().DisplaySize.y - 340.0f) / ExportDialogState::kFirstFrameHeight, 0.5f, 1.0f);
    const ImVec2 box(ExportDialogState::kFirstFrameWidth * fit, ExportDialogState::kFirstFrameHeight * fit),
        at = ImGui::GetCursorPos();
    if (s.first_frame.texture && s.first_frame.width > 0 && s.first_frame.height > 0) {
        const float k = std::min(box.x / static_cast<float>(s.first_frame.width),
                                 box.y / static_cast<float>(s.first_frame.height));
        const ImVec2 size(static_cast<float>(s.first_frame.width) * k, static_cast<float>(s.first_frame.height) * k);
        ImGui::SetCursorPos(ImVec2(at.x + (box.x - size.x) * 0.5f, at.y + (box.y - size.y) * 0.5f));
        // A render target's texture: its first row is the bottom of the picture.
        ImGui::Image(s.first_frame.texture, size, ImVec2(0.0f, 1.0f), ImVec2(1.0f, 0.0f));
        record(s, "first frame");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("The clip's first frame, framed as it will be exported");
    }
    ImGui::SetCursorPos(at);
    ImGui::Dummy(box);
    ImGui::BeginDisabled(running);
    draw_fields(s);
    ImGui::EndDisabled();
    // A fixed wrap width: wrapped text in a window sized to its content would
    // otherwise make a tall, narrow dialog.
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
    if (!s.message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.4f, 1.0f), "%s", s.message.c_str());
    ImGui::PopTextWrapPos();
    ImGui::Separator();
    if (running) {
        ImGui::ProgressBar(s.progress.fraction, ImVec2(ImGui::GetFontSize() * 20.0f, 0.0f), s.progress.text.c_str());
        record(s, "progress");
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || escape_pressed()) choice = ExportDialogChoice::cancel;
        record(s, "cancel");
    } else {
        if (ImGui::Button("Export")) choice = ExportDialogChoice::start;
        record(s, "start");
        ImGui::SameLine();
        if (ImGui::Button("Close") || escape_pressed()) choice = ExportDialogChoice::close;
        record(s, "close");
        if (!s.command.empty()) {
            ImGui::SameLine();
            if (ImGui::Button("Copy command line")) ImGui::SetClipboardText(s.command.c_str());
            record(s, "copy command");
            if (ImGui::IsItemHovered()) {
                ImGui::BeginTooltip();
                ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36.0f);
                ImGui::TextUnformatted("The same frames from the command line:");
                ImGui::TextUnformatted(s.command.c_str());
                if (!s.command_note.empty()) ImGui::TextUnformatted(s.command_note.c_str());
                ImGui::PopTextWrapPos();
                ImGui::EndTooltip();
            }
        }
    }
    if (choice == ExportDialogChoice::close) {
        s.open = false;
        s.message.clear();
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return choice;
}

}  // namespace furlab
