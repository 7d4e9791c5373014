// param_widget.cpp: one field's widget and tooltip (see header).
#include "ui/param_widget.hpp"

#include "params/field_visit.hpp"
#include "params/param_parse.hpp"
#include "ui/number_field.hpp"

#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <span>
#include <vector>

namespace furlab {

NumberSpec number_spec(const FieldInfo& f) {
    NumberSpec s;
    s.min = f.min;
    s.max = f.max;
    // Ranges over two decades feel even on a logarithmic bar.
    s.logarithmic = f.type == FieldType::Float && f.min > 0 && f.max / f.min >= 100;
    s.decimals = f.type == FieldType::Int ? 0 : 3;
    s.unit = std::string(f.unit);
    return s;
}

std::string default_text(const FieldInfo& f) {
    // The panel asks for every field's default every frame (its changed marks); the
    // defaults never change, so they are formatted once.
    static const std::vector<std::string> texts = [] {
        std::vector<std::string> t;
        for (const FieldInfo& g : fields()) t.push_back(format_value(g, default_params()));
        return t;
    }();
    const std::span<const FieldInfo> all = fields();
    if (&f >= all.data() && &f < all.data() + all.size()) return texts[static_cast<size_t>(&f - all.data())];
    return format_value(f, default_params());  // a row made up outside the table
}

std::string tooltip_text(const FieldInfo& f) {
    return std::string(f.description) + "\n\nexpects " + expected_text(f) + "\ndefault: " +
           default_text(f) + "\nright-click: reset to default";
}

bool field_widget(Look& p, const FieldInfo& f, int coat, WidgetRect& swatch) {
    // The name is the grid's left cell (property_grid.hpp): the widget's own label is hidden.
    const std::string label = "##" + std::string(f.key);
    // AlwaysClamp: a value typed with Ctrl+click is clamped to the range too.
    const ImGuiSliderFlags clamp = ImGuiSliderFlags_AlwaysClamp;
    return visit_field(f, p, coat, overloaded{
        [&](IntRef k) { return number_field(label.c_str(), k.value, number_spec(f)); },
        [&](FloatRef k) { return number_field(label.c_str(), k.value, number_spec(f)); },
        [&](BoolRef k) { return ImGui::Checkbox(label.c_str(), &k.value); },
        [&](EnumRef k) {
            int v = k.value;
            bool changed = false;
            // Past the options, a field with a path (the model's file) shows the file's name.
            const std::string* path = file_path_of(f, static_cast<const Look&>(p), coat);
            const std::string file = path ? std::filesystem::path(*path).filename().string() : "?";
            const char* preview = v >= 0 && v < static_cast<int>(k.options.size())
                                      ? k.options[static_cast<size_t>(v)].data() : file.c_str();
            if (ImGui::BeginCombo(label.c_str(), preview)) {
                for (size_t i = 0; i < k.options.size(); ++i) {
                    bool selected = static_cast<int>(i) == v;
                    if (ImGui::Selectable(std::string(k.options[i]).c_str(), selected)) {
                        changed = v != static_cast<int>(i);
                        v = static_cast<int>(i);
                    }
                }
                ImGui::EndCombo();
            }
            if (changed) k.value = v;
            return changed;
        },
        [&](ColorRef k) {
            // Where ImGui puts the colour square: at the end of the item width.
            const ImVec2 at = ImGui::GetCursorScreenPos();
            const float w = ImGui::CalcItemWidth(), side = ImGui::GetFrameHeight();
            swatch = {ImVec2(at.x + w - side, at.y), ImVec2(at.x + w, at.y + side)};
            return ImGui::ColorEdit3(label.c_str(), &k.value.x, ImGuiColorEditFlags_Float);
        },
        [&](Vec3Ref k) {
            // Angles (model_rotation): a drag of about a degree a pixel, zero allowed.
            if (f.angles)
                return ImGui::DragFloat3(label.c_str(), &k.value.x, 0.5f, static_cast<float>(f.min),
                                         static_cast<float>(f.max), "%.1f deg", clamp);
            // A direction: three components in the range; a zero vector has no direction,
            // so an edit that reaches it is undone.
            glm::vec3& d = k.value;
            glm::vec3 before = d;
            bool changed = ImGui::SliderFloat3(label.c_str(), &d.x, static_cast<float>(f.min),
                                               static_cast<float>(f.max), "%.2f", clamp);
            if (d.x == 0 && d.y == 0 && d.z == 0 && !f.may_be_zero) d = before;
            return changed;
        },
        [&](PathRef k) {
            // Applied on Enter only: each keystroke would try to load a half-typed path.
            char buf[1024];
            std::snprintf(buf, sizeof buf, "%s", k.value.c_str());
            if (!ImGui::InputText(label.c_str(), buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) return false;
            const bool changed = k.value != buf;
            k.value = buf;
            return changed;
        },
    });
}

}  // namespace furlab
