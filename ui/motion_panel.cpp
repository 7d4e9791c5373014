// motion_panel.cpp: the motion section of the stats window (see header).
#include "ui/motion_panel.hpp"

#include <imgui.h>

namespace furlab {

void draw_motion_section(MotionPanelState& state, const MotionCost& cost, bool inertia_on) {
    // The same name appends to the stats window drawn just before.
    if (!ImGui::Begin("Stats (F2)")) {
        ImGui::End();
        return;
    }
    ImGui::Separator();
    ImGui::Checkbox("Turntable", &state.turntable);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Spin the model about the up axis (Shift+drag turns it by hand);\n"
                          "with inertia > 0 the fur lags behind the turn");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120.0f);
    ImGui::SliderFloat("deg/s", &state.degrees_per_second, -360.0f, 360.0f, "%.0f");
    if (inertia_on)
        ImGui::Text("inertia: %.2f us / frame (%d steps, mean %.2f us)", cost.last_us, cost.steps, cost.mean_us);
    else
        ImGui::TextDisabled("inertia off (0): no simulation");
    ImGui::End();
}

double running_mean(double mean, double sample, bool first) { return first ? sample : mean + 0.1 * (sample - mean); }

}  // namespace furlab
