// editor_layout.cpp: the editor's windows as a layout. Where each starts (and where
// View > Reset layout puts it back), every window kept inside the viewport each frame
// (a layout saved in a bigger session must not come back off-screen, ui/window_keep),
// Escape closing the topmost popup, and the status line: one fixed strip along the
// bottom, kept free of windows, so that a message never moves or covers a widget.
// Not the windows' contents (ui/), nor the camera's framing (editor_preview.cpp).
#include "app/editor/editor.hpp"

#include "io/printable.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string_view>

namespace furlab::cli {

namespace {
constexpr float kStatusHeight = 26.0f;  // the strip the status line owns
}

void Editor::place_next_window(const char* name) {
    const ImGuiCond cond = reset_layout_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    const float h = d.y - kStatusHeight;  // what windows may use
    const std::string_view n(name);
    if (n == "furlab") {
        ImGui::SetNextWindowPos(ImVec2(d.x - 420.0f, 10.0f), cond);
        ImGui::SetNextWindowSize(ImVec2(410.0f, h - 20.0f), cond);
    } else if (n == "Shader editor") {
        // Along the left side, leaving the middle to the preview (the editor centres the
        // model between its side panels, ui/view_area.hpp): at least 300 pixels of it,
        // so that at 1024 wide the model still shows beside the code.
        const float w = std::clamp(d.x - 430.0f - 20.0f - 300.0f, 380.0f, 560.0f);
        ImGui::SetNextWindowPos(ImVec2(20.0f, 40.0f), cond);
        ImGui::SetNextWindowSize(ImVec2(w, std::min(600.0f, h - 50.0f)), cond);
    } else if (n == "Timeline") {
        // Under the preview, by the panel: the model stays framed above it.
        ImGui::SetNextWindowPos(ImVec2(d.x - 430.0f, h - 10.0f), cond, ImVec2(1.0f, 1.0f));
    } else if (n == "Stats (F2)") {
        // The bottom left corner: the model is framed in the middle of the free part.
        ImGui::SetNextWindowPos(ImVec2(10.0f, h - 10.0f), cond, ImVec2(0.0f, 1.0f));
    }
}

// At the start of the frame, before any window is drawn: Escape closes the topmost
// popup that is not a modal (modals take it as their Cancel, ui/quit_dialog.cpp);
// with none open, the model browser (ui/file_browser.hpp), the map browser, else the help.
void Editor::update_popups() {
    if (!asked_.escape) return;
    if (open_popup_count() > 0) close_top_popup();
    else if (models_.browser.open) models_.browser.open = false;
    else if (map_browser_.is_open()) map_browser_.close();
    else show_help_ = false;
}

void Editor::fit_windows() {
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    keep_windows_inside(PanelRect{0.0f, 0.0f, d.x, std::max(0.0f, d.y - kStatusHeight)}, 0.0f);
}

void Editor::say(const std::string& text, const std::string& detail, double seconds) {
    // Escaped here, where every message passes: the file, preset and model names in
    // it come from outside (a dropped file, a preset's name), and the line is also
    // printed on stderr by some callers (editor_preview.cpp) from status_.text.
    status_.text = printable(text);
    status_.detail = printable(detail);
    status_.until = glfwGetTime() + seconds;
}

void Editor::say_warning(const std::string& text, double seconds) {
    status_.warning = printable(text);
    status_.warning_until = glfwGetTime() + seconds;
}

void Editor::draw_status(double now) {
    const bool text = now < status_.until, warning = now < status_.warning_until;
    if (!text && !warning) return;
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    const ImVec2 at(0.0f, d.y - kStatusHeight), size(d.x, kStatusHeight);
    ImGui::SetNextWindowPos(at);
    ImGui::SetNextWindowSize(size);
    ImGui::SetNextWindowBgAlpha(0.75f);
    // Never focused: a window that takes the focus when it appears would end the
    // typing in the shader editor (whose save shows a message here).
    ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                          ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                          ImGuiWindowFlags_NoSavedSettings);
    if (warning) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.75f, 0.3f, 1.0f));
        ImGui::TextUnformatted(status_.warning.c_str());
        ImGui::PopStyleColor();
        if (text) ImGui::SameLine(0.0f, ImGui::GetFontSize());
    }
    // A message wider than the window is cut at a character boundary with "...",
    // never at the window's edge, and the tooltip has all of it.
    std::string shown = status_.text;
    if (text) {
        const float room = ImGui::GetContentRegionAvail().x;
        if (ImGui::CalcTextSize(shown.c_str()).x > room) {
            // The longest prefix that fits with the dots: a binary search on its length.
            size_t lo = 0, hi = shown.size();
            while (lo < hi) {
                const size_t mid = (lo + hi + 1) / 2;
                if (ImGui::CalcTextSize((shown.substr(0, mid) + "...").c_str()).x <= room) lo = mid;
                else hi = mid - 1;
            }
            size_t n = lo;
            while (n > 0 && (static_cast<unsigned char>(shown[n]) & 0xC0) == 0x80) --n;  // not inside a UTF-8 character
            shown = shown.substr(0, n) + "...";
            if (told_.status_cut != status_.text) {
                told_.status_cut = status_.text;
                test_event("status cut to " + std::to_string(n) + " of " + std::to_string(status_.text.size()) + " bytes");
            }
        }
        ImGui::TextUnformatted(shown.c_str());
    }
    ImGui::End();
    // The window takes no input, so that a click goes through to the preview; its
    // tooltip (the whole message, the full path) follows the pointer all the same.
    const bool cut = shown != status_.text;
    if (text && (cut || !status_.detail.empty()) &&
        ImGui::IsMouseHoveringRect(at, ImVec2(at.x + size.x, at.y + size.y), false)) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
        if (cut) ImGui::TextUnformatted(status_.text.c_str());
        if (!status_.detail.empty()) ImGui::TextUnformatted(status_.detail.c_str());
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

// --test-events: the panel's place when it changes, open popups when their number
// changes, what the search box shows (and where the widgets it leaves are), and at
// "ready" where the widgets are.
void Editor::tell_widget_positions() {
    char buf[160];
    for (const auto& [key, r] : panel_.rects) {
        std::snprintf(buf, sizeof buf, "widget %s at %.0f %.0f", key.c_str(), r.center().x, r.center().y);
        test_event(buf);
    }
}

void Editor::tell_layout() {
    if (!opts_.test_events) return;
    char buf[160];
    std::snprintf(buf, sizeof buf, "panel at %.0f %.0f %.0f %.0f in %d x %d", panel_rect_.min.x, panel_rect_.min.y,
                  panel_rect_.max.x, panel_rect_.max.y, fb_w_, fb_h_);
    if (told_.panel != buf) test_event(told_.panel = buf);
    if (const int n = open_popup_count(); n != told_.popups) test_event("popups open " + std::to_string(told_.popups = n));
    if (told_.search_active != panel_.search_active)
        test_event((told_.search_active = panel_.search_active) ? "search box focused" : "search box unfocused");
    // Whether the keys go to a text field (a number being typed) or to the panel and the
    // view: a test presses Up after Enter once the typing has ended.
    const std::string typing = !ImGui::GetIO().WantTextInput ? "off" : panel_.typing.empty() ? "on" : panel_.typing;
    if (typing != told_.typing) test_event("typing " + (told_.typing = typing));
    if (told_.search != panel_.search) {
        told_.search = panel_.search;
        std::string drawn;
        for (const std::string& k : panel_.drawn) drawn += " " + k;
        test_event("search \"" + told_.search + "\" draws" + drawn);
        tell_widget_positions();  // where they are now, past the ones the search hides
        // The end of the list: a test that waits for this reads every position above.
        test_event("search \"" + told_.search + "\" widgets told");
    }
    // "changed only": what it draws whenever that changes (a reset takes a row away),
    // then where those widgets are.
    std::string only = "off";
    if (panel_.only_changed) {
        only = "on draws";
        for (const std::string& k : panel_.drawn) only += " " + k;
    }
    if (told_.changed_only != only) {
        test_event("changed only " + (told_.changed_only = only));
        tell_widget_positions();
        test_event("changed only widgets told");
    }
    // A row's menu: where its items are once it is open; what it copied.
    std::string menu;
    for (const auto& [item, r] : panel_.menu_rects) {
        std::snprintf(buf, sizeof buf, "menu %s at %.0f %.0f", item.c_str(), r.center().x, r.center().y);
        menu += buf;
        menu += '\n';
    }
    if (told_.field_menu != menu) {
        told_.field_menu = menu;
        for (size_t at = 0, nl; (nl = menu.find('\n', at)) != std::string::npos; at = nl + 1)
            test_event(menu.substr(at, nl - at));
        if (!menu.empty()) test_event("menu told");
    }
    if (told_.copied != panel_.copied) test_event("copied " + (told_.copied = panel_.copied));
    std::string stats = "stats closed";
    if (show_stats_) {
        std::snprintf(buf, sizeof buf, "stats at %.0f %.0f %.0f %.0f", stats_rect_.min.x, stats_rect_.min.y,
                      stats_rect_.max.x, stats_rect_.max.y);
        stats = buf;
    }
    if (told_.stats != stats) test_event(told_.stats = stats);
    tell_preset_list();
    // The coat stack, and where its controls are whenever they move or appear (the
    // "+" menu's items once it opens).
    std::snprintf(buf, sizeof buf, "coats %d active %d solo %d", coat_count(params_), coats_.active, coats_.solo);
    if (told_.coats != buf) test_event(told_.coats = buf);
    std::string coat_widgets;
    for (const auto& [name, r] : coats_.rects) {
        std::snprintf(buf, sizeof buf, "coat widget %s at %.0f %.0f", name.c_str(), r.center().x, r.center().y);
        coat_widgets += std::string(buf) + "\n";
    }
    if (told_.coat_widgets != coat_widgets) {
        told_.coat_widgets = coat_widgets;
        for (size_t at = 0, nl; (nl = coat_widgets.find('\n', at)) != std::string::npos; at = nl + 1)
            test_event(coat_widgets.substr(at, nl - at));
        test_event("coat widgets told");
    }
    if (told_.help != show_help_) test_event((told_.help = show_help_) ? "help open" : "help closed");
    // Ready for input once every window has been laid out (by the second frame shown)
    // and the preset list, made off the frame loop, is in: its arrival moves the
    // widgets below it, and a click must land on what the picture shows.
    if (told_.ready || frame_ < 2 || presets_.scanning || list_.tell) return;
    told_.ready = true;
    auto tell = [&](const std::string& what, const WidgetRect& r) {
        std::snprintf(buf, sizeof buf, "%s at %.0f %.0f", what.c_str(), r.center().x, r.center().y);
        test_event(buf);
    };
    tell("search box", panel_.search_rect);
    tell("changed only", panel_.only_changed_rect);
    if (shaders_.show_editor && shaders_.editor.rects.count("code_area"))
        tell("shader code", shaders_.editor.rects.at("code_area"));
    tell("help button", help_button_);
    for (const auto& [key, r] : panel_.rects) tell("widget " + key, r);
    for (const auto& [key, r] : panel_.swatches) tell("swatch " + key, r);
    for (const auto& [key, r] : panel_.group_rects) tell("group " + key, r);
    test_event("ready");
}

}  // namespace furlab::cli
