// groom_panel.cpp: the Groom mode's brush settings (see header).
#include "ui/groom_panel.hpp"

#include <imgui.h>

namespace furlab {

namespace {
constexpr Brush kBrushes[] = {Brush::comb, Brush::length, Brush::cut, Brush::density,
                              Brush::color, Brush::puff, Brush::smooth, Brush::erase};

const char* brush_tip(Brush b) {
    switch (b) {
    case Brush::comb: return "Comb: the fur lies the way you stroke";
    case Brush::length: return "Length: grows the fur; Ctrl shrinks it";
    case Brush::cut: return "Cut: sets the length to the value below";
    case Brush::density: return "Density: adds fur; Ctrl removes it";
    case Brush::color: return "Colour: paints the tint below over the coat's colours";
    case Brush::puff: return "Puff: stands the fur back up along the normal";
    case Brush::smooth: return "Smooth: averages the map chosen below";
    case Brush::erase: return "Erase: back to unpainted, on the map chosen below";
    }
    return "";
}

bool map_combo(const char* label, GroomMap& m, bool with_comb) {
    int i = static_cast<int>(m);
    const char* names[] = {"comb", "length", "density", "color"};
    bool changed = false;
    if (ImGui::BeginCombo(label, names[i])) {
        for (int k = with_comb ? 0 : 1; k < 4; ++k)
            if (ImGui::Selectable(names[k], k == i)) {
                m = static_cast<GroomMap>(k);
                changed = true;
            }
        ImGui::EndCombo();
    }
    return changed;
}
}  // namespace

Stroke stroke_settings(const GroomPanelState& s, bool invert) {
    Stroke st;
    st.brush = s.brush;
    st.radius = s.radius;
    st.strength = s.strength;
    st.falloff = s.falloff;
    st.mirror_x = s.mirror_x;
    st.invert = invert && (s.brush == Brush::length || s.brush == Brush::density);
    st.value = s.cut_value;
    st.color = glm::vec3(s.color[0], s.color[1], s.color[2]);
    st.map = s.active;
    return st;
}

Stroke fill_settings(const GroomPanelState& s) {
    Stroke st;
    st.is_fill = true;
    st.fill.kind = s.fill;
    st.fill.map = s.fill_map;
    st.fill.low = s.fill_low;
    st.fill.high = s.fill_high;
    st.fill.strength = 1.0f;
    st.fill.from = s.fill_from;
    st.fill.radius = s.fill_reach;
    return st;
}

GroomAction draw_groom_panel(GroomPanelState& s, size_t strokes, bool several_coats) {
    GroomAction action = GroomAction::none;
    if (!ImGui::CollapsingHeader("groom", ImGuiTreeNodeFlags_DefaultOpen)) return action;
    s.rects["groom"] = WidgetRect::of_last_item();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Drag on the model paints; Alt+drag, the middle button or a drag off the model orbits; [ ] the radius; G leaves.");
    ImGui::PopStyleColor();
    for (size_t i = 0; i < std::size(kBrushes); ++i) {
        const Brush b = kBrushes[i];
        if (i % 4) ImGui::SameLine();
        const bool on = s.brush == b;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (ImGui::Button(brush_name(b), ImVec2(ImGui::GetFontSize() * 4.6f, 0))) s.brush = b;
        if (on) ImGui::PopStyleColor();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (key %zu)", brush_tip(b), i + 1);
        s.rects[std::string("brush ") + brush_name(b)] = WidgetRect::of_last_item();
    }
    ImGui::SliderFloat("radius", &s.radius, 0.01f, 1.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("In model units (the model's radius is 1); [ and ] in the view");
    ImGui::SliderFloat("strength", &s.strength, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("falloff", &s.falloff, 0.0f, 1.0f, "%.2f");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("How much of the radius the brush fades over: 1 soft, 0 a hard edge");
    if (s.brush == Brush::cut) ImGui::SliderFloat("cut to", &s.cut_value, 0.0f, 1.0f, "%.2f");
    if (s.brush == Brush::color) ImGui::ColorEdit3("tint", s.color);
    if (s.brush == Brush::smooth || s.brush == Brush::erase) map_combo("on map", s.active, true);
    ImGui::Checkbox("X mirror", &s.mirror_x);
    if (several_coats) {
        ImGui::SameLine();
        ImGui::Checkbox("all coats", &s.all_coats);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Length, density and colour strokes paint every coat; off: only the coat shown below");
    }
    if (ImGui::TreeNode("fill from the surface")) {
        int k = static_cast<int>(s.fill);
        const char* kinds[] = {"height", "facing_up", "facing_down", "curvature", "distance"};
        ImGui::Combo("measure", &k, kinds, 5);
        s.fill = static_cast<FillKind>(k);
        map_combo("fill map", s.fill_map, false);
        ImGui::SliderFloat("where low", &s.fill_low, 0.0f, 1.0f, "%.2f");
        ImGui::SliderFloat("where high", &s.fill_high, 0.0f, 1.0f, "%.2f");
        const bool distance = s.fill == FillKind::distance;
        if (distance) {
            ImGui::SliderFloat("reach", &s.fill_reach, 0.05f, 2.0f, "%.2f");
            if (ImGui::Button(s.picking_from ? "Click the model..." : "Pick the point")) s.picking_from = !s.picking_from;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("The next click on the model is where the distance is 0");
            s.rects["pick the point"] = WidgetRect::of_last_item();
            ImGui::SameLine();
            if (s.has_from) ImGui::Text("%.2f, %.2f, %.2f", s.fill_from.x, s.fill_from.y, s.fill_from.z);
            else ImGui::TextDisabled("no point yet");
        }
        ImGui::BeginDisabled(distance && !s.has_from);
        if (ImGui::Button("Fill")) action = GroomAction::fill;
        ImGui::EndDisabled();
        s.rects["fill"] = WidgetRect::of_last_item();
        ImGui::TreePop();
    }
    if (ImGui::Button("Copy strokes")) action = GroomAction::copy_strokes;
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The %zu strokes as a strokes file, for furlab groom --strokes (replays on a new model)", strokes);
    s.rects["copy strokes"] = WidgetRect::of_last_item();
    ImGui::SameLine();
    if (ImGui::Button("Leave Groom")) action = GroomAction::leave;
    if (!s.note.empty()) ImGui::TextWrapped("%s", s.note.c_str());
    return action;
}

}  // namespace furlab
