// shader_editor_panel.cpp: the shader editor window (see header).
// ImGui 1.86's multiline text field has no line numbers and cannot colour lines, so
// the field is made as tall and wide as its text (it never scrolls itself) inside a
// scrolling child window, with a transparent background: the child's draw list,
// drawn before the field, carries the red bands of the marked lines, which then
// scroll with the text. The line numbers are a second child beside it, drawn level
// with the text's lines. The caret is followed by scrolling the child, which ImGui
// would otherwise do inside the field.
#include "ui/shader_editor_panel.hpp"

#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

namespace furlab {

std::vector<int> marked_lines(const std::vector<ShaderLineMark>& marks, const std::string& path) {
    std::vector<int> lines;
    for (const ShaderLineMark& m : marks)
        if (m.path == path && m.line > 0) lines.push_back(m.line);
    std::sort(lines.begin(), lines.end());
    lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
    return lines;
}

namespace {

constexpr ImU32 kMarkBand = IM_COL32(150, 35, 35, 150);
constexpr ImU32 kMarkNumber = IM_COL32(255, 110, 110, 255);
constexpr ImU32 kNumber = IM_COL32(120, 120, 130, 255);

struct Caret {
    int line = 1;
    float x = 0;        // pixels from the start of its line
    bool enter = false;  // Enter was pressed this frame: indent the new line
};

// Where the field's caret is, read while the field is active; after an Enter, the
// new line gets the indentation of the one before.
int on_text_callback(ImGuiInputTextCallbackData* data) {
    Caret* caret = static_cast<Caret*>(data->UserData);
    if (caret->enter && data->CursorPos > 0 && data->Buf[data->CursorPos - 1] == '\n') {
        const std::string indent =
            indent_after_newline(std::string_view(data->Buf, static_cast<size_t>(data->BufTextLen)),
                                 static_cast<size_t>(data->CursorPos));
        if (!indent.empty()) data->InsertChars(data->CursorPos, indent.data(), indent.data() + indent.size());
        caret->enter = false;
    }
    const char* begin = data->Buf;
    const char* at = data->Buf + data->CursorPos;
    caret->line = 1 + static_cast<int>(std::count(begin, at, '\n'));
    const char* line_start = at;
    while (line_start > begin && line_start[-1] != '\n') --line_start;
    caret->x = ImGui::CalcTextSize(line_start, at).x;
    return 0;
}

std::string file_name_of(const std::string& path) {
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

void record(ShaderEditorState& s, const std::string& name) {
    s.rects[name] = WidgetRect::of_last_item();
}

// The code area of document `d`: a gutter with the line numbers (its own child, so it
// stays put when the text scrolls sideways), and the text with its marked lines in a
// scrolling child; scrolls to `s.scroll_to_line` and keeps the caret in view.
void draw_code(ShaderEditorState& s, ShaderDocument& d, float height) {
    const ImGuiStyle& st = ImGui::GetStyle();
    const float line_h = ImGui::GetTextLineHeight();
    const int n_lines = 1 + static_cast<int>(std::count(d.text.begin(), d.text.end(), '\n'));
    const std::string widest = std::to_string(n_lines);
    const float gutter = ImGui::CalcTextSize(widest.c_str()).x + ImGui::CalcTextSize("00").x;
    const ImVec2 start = ImGui::GetCursorScreenPos();
    const std::vector<int> marked = marked_lines(s.marks, d.path);

    ImGui::SetCursorScreenPos(ImVec2(start.x + gutter, start.y));
    ImGui::BeginChild("##code", ImVec2(0, height), true, ImGuiWindowFlags_HorizontalScrollbar);
    record(s, "code");
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 text_size = ImGui::CalcTextSize(d.text.data(), d.text.data() + d.text.size());
    const ImVec2 field(std::max(avail.x, text_size.x + 2 * st.FramePadding.x + 4 * line_h),
                       std::max(avail.y, (n_lines + 1) * line_h + 2 * st.FramePadding.y));
    const float top = origin.y + st.FramePadding.y;  // screen y of line 1
    auto line_y = [&](int line) { return top + static_cast<float>(line - 1) * line_h; };
    const ImVec2 code_pos = ImGui::GetWindowPos(), code_size = ImGui::GetWindowSize();
    const int first = std::max(1, static_cast<int>((code_pos.y - top) / line_h));
    const int last = std::min(n_lines, static_cast<int>((code_pos.y + code_size.y - top) / line_h) + 2);
    s.first_visible_line = std::max(1, static_cast<int>(std::ceil((code_pos.y + st.WindowPadding.y - top) / line_h)) + 1);
    s.last_visible_line = std::min(
        n_lines, static_cast<int>((code_pos.y + code_size.y - st.WindowPadding.y - st.ScrollbarSize - top) / line_h));

    // The bands of the marked lines, behind the (transparent) field.
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (int line : marked)
        if (line >= first && line <= last)
            dl->AddRectFilled(ImVec2(origin.x, line_y(line)), ImVec2(origin.x + field.x, line_y(line) + line_h), kMarkBand);

    Caret caret;
    caret.enter = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), true) ||
                  ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), true);
    ImGui::PushStyleColor(ImGuiCol_FrameBg, IM_COL32(0, 0, 0, 0));
    ImGui::InputTextMultiline("##text", &d.text, field,
                              ImGuiInputTextFlags_AllowTabInput | ImGuiInputTextFlags_CallbackAlways,
                              on_text_callback, &caret);
    ImGui::PopStyleColor();
    record(s, "text");
    s.text_active = ImGui::IsItemActive();

    // Scrolling: to a line asked for, or after the caret when it moved.
    const float view_h = code_size.y - 2 * st.WindowPadding.y - st.ScrollbarSize;
    const float view_w = code_size.x - 2 * st.WindowPadding.x - st.ScrollbarSize;
    // A line's top in scroll units: the scroll at which it is the first line shown.
    auto content_y = [&](int line) { return line_y(line) - origin.y; };
    if (s.scroll_to_line > 0) {
        ImGui::SetScrollY(std::max(0.0f, content_y(s.scroll_to_line) - view_h / 3));
        s.scroll_to_line = 0;
    } else if (s.text_active && (caret.line != s.caret_line || view_h != s.code_view_height)) {
        // The caret moved, or the area changed size (messages above it, problems
        // below it appear after a save).
        const float y = content_y(caret.line), scroll = ImGui::GetScrollY();
        if (y < scroll) ImGui::SetScrollY(std::max(0.0f, y - st.FramePadding.y));
        else if (y + line_h > scroll + view_h) ImGui::SetScrollY(y + line_h - view_h);
    }
    if (s.text_active) {
        const float x = st.WindowPadding.x + st.FramePadding.x + caret.x, scroll = ImGui::GetScrollX();
        if (x < scroll) ImGui::SetScrollX(std::max(0.0f, x - 4 * line_h));
        else if (x + line_h > scroll + view_w) ImGui::SetScrollX(x + 4 * line_h - view_w);
        s.caret_line = caret.line;
    }
    s.code_view_height = view_h;
    const bool code_hovered = ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows);  // the field is a child
    ImGui::EndChild();
    record(s, "code_area");
    const ImVec2 after = ImGui::GetCursorScreenPos();

    // The gutter, level with the text's lines.
    ImGui::SetCursorScreenPos(start);
    ImGui::BeginChild("##gutter", ImVec2(gutter, code_size.y), false,
                      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    ImDrawList* gl = ImGui::GetWindowDrawList();
    for (int line = first; line <= last; ++line) {
        const std::string num = std::to_string(line);
        const bool bad = std::binary_search(marked.begin(), marked.end(), line);
        const float x = start.x + gutter - ImGui::CalcTextSize("0").x - ImGui::CalcTextSize(num.c_str()).x;
        if (bad) gl->AddRectFilled(ImVec2(start.x, line_y(line)), ImVec2(start.x + gutter, line_y(line) + line_h), kMarkBand);
        gl->AddText(ImVec2(x, line_y(line)), bad ? kMarkNumber : kNumber, num.c_str());
    }
    const bool gutter_hovered = ImGui::IsWindowHovered();
    ImGui::EndChild();
    // Back below the code. SetCursorScreenPos alone would count the spacing after the
    // code as content, 4 px past the window's bottom: a scrollbar whenever the window
    // was focused. An empty item there advances the cursor as a real one does.
    ImGui::SetCursorScreenPos(ImVec2(after.x, after.y - ImGui::GetStyle().ItemSpacing.y));
    ImGui::Dummy(ImVec2(0.0f, 0.0f));

    // The messages of a marked line, on hover anywhere on it.
    if (code_hovered || gutter_hovered) {
        const ImVec2 mouse = ImGui::GetIO().MousePos;
        const int line = static_cast<int>((mouse.y - top) / line_h) + 1;
        if (mouse.y >= top && std::binary_search(marked.begin(), marked.end(), line)) {
            ImGui::BeginTooltip();
            for (const ShaderLineMark& m : s.marks)
                if (m.path == d.path && m.line == line) ImGui::TextUnformatted(m.message.c_str());
            ImGui::EndTooltip();
        }
    }
}

// The bar between the file list and the code: dragged, it sets the list's width;
// double-clicked, it fits the list to the names again.
void draw_splitter(ShaderEditorState& s, float files_w) {
    const float w = ImGui::GetStyle().ItemSpacing.x + 2.0f;
    // As tall as the list (just drawn): a taller bar would make the window scroll.
    const float h = std::max(1.0f, ImGui::GetItemRectSize().y);
    ImGui::InvisibleButton("##split", ImVec2(w, h));
    record(s, "splitter");
    const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
    if (hot) {
        ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
        ImGui::SetTooltip("Drag to widen the code; double-click to fit the file names");
    }
    if (ImGui::IsItemActive()) s.files_width = files_w + ImGui::GetIO().MouseDelta.x;
    if (hot && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) s.files_width = 0;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const float x = (a.x + b.x) * 0.5f;
    ImGui::GetWindowDrawList()->AddLine(ImVec2(x, a.y), ImVec2(x, b.y),
                                        ImGui::GetColorU32(hot ? ImGuiCol_SeparatorActive : ImGuiCol_Separator),
                                        hot ? 2.0f : 1.0f);
}

// After Save and Revert: the caret's line, and the file's name with "(unsaved)", cut
// from the front with "..." when the row is too narrow (the full path in a tooltip),
// so that nothing on the row is lost past the window's edge.
void draw_file_line(ShaderEditorState& s, const ShaderDocument& d) {
    const std::string where = "line " + std::to_string(s.caret_line) + "   ";
    const std::string tail = d.dirty() ? "  (unsaved)" : "";
    const float room = ImGui::GetContentRegionAvail().x;
    std::string shown = d.path + tail;
    if (ImGui::CalcTextSize((where + shown).c_str()).x > room) {
        shown = d.name + tail;
        std::string path = d.path;
        while (path.size() > d.name.size() &&
               ImGui::CalcTextSize((where + "..." + path + tail).c_str()).x > room)
            path.erase(0, 1);
        if (path.size() > d.name.size()) shown = "..." + path + tail;
    }
    ImGui::TextDisabled("%s%s", where.c_str(), shown.c_str());
    record(s, "file_line");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d.path.c_str());
}

}  // namespace

ShaderEditorAction draw_shader_editor(ShaderEditorState& s, bool save_shortcut, bool* open) {
    ShaderEditorAction action;
    s.rects.clear();
    s.window = WidgetRect{};
    s.text_active = false;
    // Where it goes is the editor's (app/editor/editor_layout.cpp, which also puts it
    // back on View > Reset layout); drawn alone (tests, tools) it takes these.
    if (!(GImGui->NextWindowData.Flags & ImGuiNextWindowDataFlags_HasPos)) {
        ImGui::SetNextWindowPos(ImVec2(20.0f, 40.0f), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize(ImVec2(560.0f, 600.0f), ImGuiCond_FirstUseEver);
    }
    if (!ImGui::Begin("Shader editor", open)) {
        s.focused = false;
        ImGui::End();
        return action;
    }
    s.focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
    s.window = WidgetRect::of_current_window();
    if (s.current != s.shown) s.confirm_revert = false;
    auto choose = [&](int index) {
        s.current = index;
        s.confirm_revert = false;
        if (!s.docs[static_cast<size_t>(index)].loaded) action = {ShaderEditorAction::open, index};
    };

    // The files, in a column as wide as the longest name or as the artist dragged it;
    // at least a few letters, and never so wide that the code has no room.
    float names_w = ImGui::CalcTextSize("no shader files").x;
    for (const ShaderDocument& d : s.docs) names_w = std::max(names_w, ImGui::CalcTextSize((d.name + " *").c_str()).x);
    const float fit_w = names_w + 3 * ImGui::GetStyle().WindowPadding.x;
    const float room = ImGui::GetContentRegionAvail().x;
    const float files_w = std::clamp(s.files_width > 0 ? s.files_width : fit_w, 40.0f, std::max(40.0f, room - 160.0f));
    ImGui::BeginChild("##files", ImVec2(files_w, 0.0f), true);
    for (size_t i = 0; i < s.docs.size(); ++i) {
        const ShaderDocument& d = s.docs[i];
        const bool bad = !marked_lines(s.marks, d.path).empty();
        if (bad) ImGui::PushStyleColor(ImGuiCol_Text, kMarkNumber);
        const std::string label = d.name + (d.dirty() ? " *" : "") + "##" + d.name;
        if (ImGui::Selectable(label.c_str(), static_cast<int>(i) == s.current)) choose(static_cast<int>(i));
        if (bad) ImGui::PopStyleColor();
        record(s, "file:" + d.name);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d.path.c_str());
    }
    if (s.docs.empty()) ImGui::TextDisabled("no shader files");
    ImGui::EndChild();
    record(s, "files");
    ImGui::SameLine(0.0f, 0.0f);
    draw_splitter(s, files_w);
    ImGui::SameLine(0.0f, 0.0f);

    ImGui::BeginGroup();
    if (s.current < 0 || s.current >= static_cast<int>(s.docs.size()) || !s.docs[static_cast<size_t>(s.current)].loaded) {
        ImGui::TextDisabled("Choose a file on the left to edit it here.");
        ImGui::TextDisabled("Ctrl+S saves and rebuilds; files saved by other editors reload too.");
    } else {
        ShaderDocument& d = s.docs[static_cast<size_t>(s.current)];
        if (ImGui::Button("Save")) action = {ShaderEditorAction::save, s.current};
        record(s, "save");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Ctrl+S: write the file and rebuild the shaders");
        ImGui::SameLine();
        if (ImGui::Button("Revert")) {
            if (d.dirty()) s.confirm_revert = true;
            else action = {ShaderEditorAction::revert, s.current};
        }
        record(s, "revert");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Replace the text with the file on disk");
        ImGui::SameLine();
        draw_file_line(s, d);
        if (s.confirm_revert) {
            // The question wraps and the answers go below it: a narrow editor window
            // must not clip them.
            ImGui::PushTextWrapPos(0.0f);
            ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "Drop your unsaved edits to %s?", d.name.c_str());
            ImGui::PopTextWrapPos();
            if (ImGui::Button("Drop them")) {
                action = {ShaderEditorAction::revert, s.current};
                s.confirm_revert = false;
            }
            record(s, "revert_confirm");
            ImGui::SameLine();
            if (ImGui::Button("Keep editing")) s.confirm_revert = false;
            record(s, "revert_cancel");
        }
        if (d.disk_changed) {
            ImGui::PushTextWrapPos(0.0f);
            ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "%s changed on disk while you had unsaved edits.",
                               d.name.c_str());
            ImGui::PopTextWrapPos();
            if (ImGui::Button("Load the file from disk")) action = {ShaderEditorAction::take_disk, s.current};
            record(s, "take_disk");
            ImGui::SameLine();
            if (ImGui::Button("Keep my edits")) action = {ShaderEditorAction::keep_mine, s.current};
            record(s, "keep_mine");
        }
        for (const std::string& m : s.messages) ImGui::TextWrapped("%s", m.c_str());

        // The code, with room below for the diagnostics list.
        const float row = ImGui::GetTextLineHeightWithSpacing();
        const float list_h = s.marks.empty() ? 0.0f : row * static_cast<float>(std::min<size_t>(s.marks.size(), 5) + 1);
        draw_code(s, d, -list_h);
        if (!s.marks.empty()) {
            ImGui::TextDisabled("%zu problem(s); click one to go to it", s.marks.size());
            ImGui::BeginChild("##problems", ImVec2(0, 0), false);
            for (size_t i = 0; i < s.marks.size(); ++i) {
                const ShaderLineMark& m = s.marks[i];
                const std::string label = file_name_of(m.path) + (m.line > 0 ? ":" + std::to_string(m.line) : "") +
                                          ": " + m.message + "##mark" + std::to_string(i);
                if (ImGui::Selectable(label.c_str())) {
                    for (size_t k = 0; k < s.docs.size(); ++k)
                        if (s.docs[k].path == m.path) {
                            choose(static_cast<int>(k));
                            s.scroll_to_line = m.line;
                        }
                }
                record(s, "mark:" + std::to_string(i));
            }
            ImGui::EndChild();
        }
    }
    ImGui::EndGroup();
    if (save_shortcut && s.focused && action.kind == ShaderEditorAction::none && s.current >= 0 &&
        s.docs[static_cast<size_t>(s.current)].loaded)
        action = {ShaderEditorAction::save, s.current};
    s.shown = s.current;
    ImGui::End();
    return action;
}

std::string indent_after_newline(std::string_view text, size_t cursor) {
    if (cursor == 0 || cursor > text.size() || text[cursor - 1] != '\n') return "";
    const size_t end = cursor - 1;  // the newline that ended the line
    size_t start = end;
    while (start > 0 && text[start - 1] != '\n') --start;
    size_t i = start;
    while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
    std::string indent(text.substr(start, i - start));
    size_t last = end;
    while (last > start && (text[last - 1] == ' ' || text[last - 1] == '\t' || text[last - 1] == '\r')) --last;
    if (last > start && text[last - 1] == '{') indent += "    ";
    return indent;
}

}  // namespace furlab
