// param_panel.cpp: the table-generated parameter widgets (see header).
#include "ui/param_panel.hpp"

#include "params/field_visit.hpp"
#include "params/param_parse.hpp"
#include "ui/param_menu.hpp"
#include "ui/param_widget.hpp"
#include "ui/number_field.hpp"
#include "ui/param_search.hpp"
#include "ui/property_grid.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <span>
#include <vector>

namespace furlab {

WidgetRect WidgetRect::of_last_item() { return {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()}; }

WidgetRect WidgetRect::of_current_window() {
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    return {pos, ImVec2(pos.x + size.x, pos.y + size.y)};
}
namespace {

using P = Look;

bool blank(const char* text) {
    for (const char* c = text; *c; ++c)
        if (*c != ' ' && *c != '\t') return false;
    return true;
}

}  // namespace

void reset_field(P& p, const FieldInfo& f, int coat) {
    std::string text = default_text(f);
    apply_value(p, f, text, coat);
}

void reset_group(P& p, std::string_view group, int coat) {
    for (const FieldInfo& f : fields())
        if (f.group == group) reset_field(p, f, coat);
}

bool draw_param_widgets(P& p, PanelState& s, const ParamPart& part) {
    if (!s.initialised) {
        s.committed = p;
        s.initialised = true;
    }
    if (part.which != ParamPart::all_but) {
        s.drawn.clear();
        s.rects.clear();
        s.group_rects.clear();
        s.swatches.clear();
        s.name_rects.clear();
        s.menu_rects.clear();
        s.typing.clear();
    }
    bool changed = false;
    std::string_view group;
    bool open = false;
    const bool searching = !blank(s.search);
    const std::span<const FieldInfo> all = fields();
    // Which of this part's fields differ from their defaults, and how many per group,
    // for the marks, the headers' counts and "changed only".
    auto in_part = [&](const FieldInfo& f) {
        if ((part.which == ParamPart::only && f.group != part.group) ||
            (part.which == ParamPart::all_but && f.group == part.group))
            return false;
        return !((part.scopes == ParamPart::look && f.scope == Scope::coat) ||
                 (part.scopes == ParamPart::coat && f.scope != Scope::coat));
    };
    std::vector<char> differs(all.size(), 0);
    std::map<std::string_view, int> changed_in;
    for (size_t i = 0; i < all.size(); ++i)
        if (in_part(all[i]) && format_value(all[i], p, part.coat_index) != default_text(all[i])) {
            differs[i] = 1;
            ++changed_in[all[i].group];
        }
    bool in_grid = false;
    auto end_grid = [&] {
        if (in_grid) end_property_grid();
        in_grid = false;
    };
    const std::string prefix = part.key_prefix();
    if (!prefix.empty()) ImGui::PushID(prefix.c_str());
    for (size_t i = 0; i < all.size(); ++i) {
        const FieldInfo& f = all[i];
        if (!in_part(f) || (s.only_changed && !differs[i])) continue;
        if (searching) {
            if (!field_matches(f, s.search)) continue;
            if (f.group != group) {
                end_grid();
                group = f.group;
                ImGui::TextDisabled("%s", std::string(group).c_str());
            }
            open = true;
        } else if (f.group != group) {
            end_grid();
            group = f.group;
            const std::string header(group);
            const int n = changed_in.count(group) ? changed_in[group] : 0;
            // The count in the label, the ID by the group's name alone: a count that
            // changes keeps the header (and whether it is open).
            const std::string label = header + (n > 0 ? " (" + std::to_string(n) + " changed)" : "") + "###" + header;
            ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
            open = ImGui::CollapsingHeader(label.c_str());
            s.group_rects[header] = WidgetRect::of_last_item();
            if (ImGui::BeginPopupContextItem(("group-menu-" + header).c_str())) {
                if (ImGui::MenuItem(("Reset group \"" + header + "\"").c_str(), nullptr, false, n > 0)) {
                    reset_group(p, group, part.coat_index);
                    changed = true;
                }
                ImGui::EndPopup();
            }
        }
        if (!open) continue;
        if (!in_grid && !(in_grid = begin_property_grid(s.reset_columns))) continue;
        const std::string key = prefix + std::string(f.key);
        const float browse = f.type == FieldType::Path ? ImGui::CalcTextSize("...").x +
                                                             ImGui::GetStyle().FramePadding.x * 2.0f +
                                                             ImGui::GetStyle().ItemSpacing.x
                                                       : 0.0f;
        if (property_row(std::string(f.label), differs[i], browse)) ImGui::SetTooltip("%s", tooltip_text(f).c_str());
        s.name_rects[key] = WidgetRect::of_last_item();
        // Right-click on the name or the value: the row's menu.
        const std::string menu = "field-menu-" + key;
        ImGui::OpenPopupOnItemClick(menu.c_str(), ImGuiPopupFlags_MouseButtonRight);
        WidgetRect swatch{};
        changed |= field_widget(p, f, part.coat_index, swatch);
        if (f.type == FieldType::Color) s.swatches[key] = swatch;
        s.drawn.push_back(key);
        s.rects[key] = WidgetRect::of_last_item();
        if (ImGui::IsItemActive() && ImGui::GetIO().WantTextInput) s.typing = key;
        property_focus_outline();
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s", tooltip_text(f).c_str());
        ImGui::OpenPopupOnItemClick(menu.c_str(), ImGuiPopupFlags_MouseButtonRight);
        changed |= field_menu(p, f, part.coat_index, menu, differs[i], s);
        if (f.type == FieldType::Path) {
            // A file field's browser, with a preview of the image.
            ImGui::SameLine();
            if (ImGui::SmallButton(("...##browse-" + key).c_str())) s.browse_field = key;
            s.rects["browse " + key] = WidgetRect::of_last_item();
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("Choose the image in a browser that shows it");
        }
        if (property_reset("##reset-" + key, differs[i], "Reset to the default, " + default_text(f))) {
            reset_field(p, f, part.coat_index);
            changed = true;
        }
        if (differs[i]) s.rects["reset " + key] = WidgetRect::of_last_item();
    }
    end_grid();
    if (!prefix.empty()) ImGui::PopID();
    // Whether any field matches at all: draw_search_outcome says so once, after the
    // shaders' own parameters, which may match where no field does.
    if (searching && part.which != ParamPart::only) {
        s.fields_match = false;
        for (const FieldInfo& f : fields()) s.fields_match |= field_matches(f, s.search);
    }
    return changed;
}

void draw_param_search(PanelState& s) {
    if (s.focus_search) ImGui::SetKeyboardFocusHere();
    s.focus_search = false;
    // The box fills the row but for "changed only" beside it.
    const char* only_label = "changed only";
    ImGui::SetNextItemWidth(-(ImGui::CalcTextSize(only_label).x + ImGui::GetFrameHeight() +
                              ImGui::GetStyle().ItemInnerSpacing.x + ImGui::GetStyle().ItemSpacing.x));
    const bool was_active = s.search_active;
    ImGui::InputTextWithHint("##search", "search parameters (Ctrl+F)", s.search, sizeof s.search);
    s.search_rect = WidgetRect::of_last_item();
    // Escape clears the search (ImGui's own Escape would put back the text from before
    // the box was clicked); Enter, like Escape, gives the keyboard back to the view, so
    // that F frames and the other keys work again.
    if (was_active && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) s.search[0] = '\0';
    if (ImGui::IsItemActive() &&
        (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), false)))
        ImGui::SetWindowFocus(nullptr);
    s.search_active = ImGui::IsItemActive();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Shows only the parameters whose label, key, group or description\nhas every word typed here");
    ImGui::SameLine();
    ImGui::Checkbox(only_label, &s.only_changed);
    s.only_changed_rect = WidgetRect::of_last_item();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Shows only the settings that differ from their defaults");
}

bool draw_shader_param_widgets(P& p, const std::vector<ShaderParamDecl>& decls, const std::vector<std::string>& issues,
                               PanelState& s) {
    if (decls.empty() && issues.empty()) return false;
    const bool searching = !blank(s.search);
    auto matches = [&](const ShaderParamDecl& d) {
        FieldInfo f{};
        f.key = d.name;
        f.label = d.label;
        f.group = "shader parameters";
        // What the widget is, as the built-in fields' descriptions say it: "colour"
        // finds a shader's Tint.
        f.description = d.kind == ShaderParamKind::Color ? "colour" : d.kind == ShaderParamKind::Toggle ? "toggle switch" : "";
        return field_matches(f, s.search);
    };
    if (searching) {
        bool any = false;
        for (const ShaderParamDecl& d : decls) any |= matches(d);
        s.shader_params_match = any;
        if (!any) return false;
        ImGui::TextDisabled("shader parameters");
    } else {
        ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
        if (!ImGui::CollapsingHeader("shader parameters")) return false;
    }
    bool changed = false;
    // In the grid as the table's settings are: names left, values right, a changed
    // value marked with its reset at the row's end.
    const bool grid = !decls.empty() && begin_property_grid(s.reset_columns);
    for (const ShaderParamDecl& d : decls) {
        if (!grid) break;
        if (searching && !matches(d)) continue;
        ShaderParamValue v = shader_param_value(d, p.shader_params);
        const bool differs = v.numbers != d.default_value;
        if (s.only_changed && !differs) continue;
        const std::string tip = "uniform " + d.name + ", declared in " + d.file + ":" + std::to_string(d.line) +
                                "\nright-click: reset to default";
        if (property_row(d.label, differs)) ImGui::SetTooltip("%s", tip.c_str());
        const std::string label = "##" + d.name;
        bool edited = false;
        switch (d.kind) {
        case ShaderParamKind::Float:
            edited = number_field(label.c_str(), v.numbers[0], NumberSpec{d.min, d.max, false, 3, ""});
            break;
        case ShaderParamKind::Color:
            edited = ImGui::ColorEdit3(label.c_str(), v.numbers.data(), ImGuiColorEditFlags_Float);
            break;
        case ShaderParamKind::Toggle: {
            bool on = v.numbers[0] != 0.0f;
            edited = ImGui::Checkbox(label.c_str(), &on);
            v.numbers[0] = on ? 1.0f : 0.0f;
            break;
        }
        }
        s.drawn.push_back(d.name);
        s.rects[d.name] = WidgetRect::of_last_item();
        property_focus_outline();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip.c_str());
        if (ImGui::BeginPopupContextItem(("shader-param-menu-" + d.name).c_str())) {
            if (ImGui::MenuItem("Reset to default")) {
                v.numbers = d.default_value;
                edited = true;
            }
            ImGui::EndPopup();
        }
        if (property_reset("##reset-" + d.name, differs, "Reset to the default")) {
            v.numbers = d.default_value;
            edited = true;
        }
        if (edited) {
            p.shader_params[d.name] = v;
            changed = true;
        }
    }
    if (grid) end_property_grid();
    for (const std::string& issue : issues) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", issue.c_str());
    return changed;
}

void draw_search_outcome(PanelState& s) {
    if (!blank(s.search) && !s.fields_match && !s.shader_params_match)
        ImGui::TextDisabled("no parameter matches \"%s\"", s.search);
    s.shader_params_match = false;  // set again by the next frame's shader parameters
}

void commit_edits(const P& p, PanelState& s, EditHistory& history) {
    // A drag in progress is not a step yet; its end is.
    if (ImGui::IsAnyItemActive()) return;
    // Formatted (as saved) only when the look or the last step changed since.
    const uint64_t now = s.edited_revision.observe(p), then = s.committed_revision.observe(s.committed);
    if (s.edit_unchanged.get(now, then, [&] { return equal_as_saved(s.committed, p); })) return;
    history.record(s.committed, p);
    s.committed = p;
}

bool apply_undo_shortcut(char key, bool ctrl, bool shift, P& p, PanelState& s, EditHistory& history) {
    if (!ctrl || ImGui::GetIO().WantTextInput) return false;
    bool changed = false;
    if (key == 'Z') changed = shift ? history.redo(p) : history.undo(p);
    else if (key == 'Y') changed = history.redo(p);
    if (changed) s.committed = p;
    return changed;
}

bool handle_undo_keys(P& p, PanelState& s, EditHistory& history) {
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false))
        return apply_undo_shortcut('Z', io.KeyCtrl, io.KeyShift, p, s, history);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y), false))
        return apply_undo_shortcut('Y', io.KeyCtrl, io.KeyShift, p, s, history);
    return false;
}

}  // namespace furlab
