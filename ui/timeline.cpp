// timeline.cpp: the clip strip (see header).
#include "ui/timeline.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace furlab {

TimelineEdit draw_timeline(TimelineState& state, const std::vector<TimelineClip>& clips, int& clip) {
    TimelineEdit edit;
    if (!ImGui::Begin("Timeline", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return edit;
    }
    auto label = [&](int c) {
        if (c < 0 || c >= static_cast<int>(clips.size())) return std::string("bind pose");
        char len[32];
        std::snprintf(len, sizeof len, " (%.2f s)", clips[static_cast<size_t>(c)].duration);
        return std::to_string(c) + ": " + clips[static_cast<size_t>(c)].name + len;
    };
    ImGui::SetNextItemWidth(200.0f);
    if (ImGui::BeginCombo("##clip", label(clip).c_str())) {
        for (int c = -1; c < static_cast<int>(clips.size()); ++c)
            if (ImGui::Selectable(label(c).c_str(), c == clip)) {
                edit.clip_changed = c != clip;
                clip = c;
            }
        ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Which of the model's clips plays; the bind pose is the model still");
    const bool has_clip = clip >= 0 && clip < static_cast<int>(clips.size());
    ImGui::BeginDisabled(!has_clip);
    ImGui::SameLine();
    if (ImGui::Button(state.playing ? "Pause" : "Play", ImVec2(60.0f, 0.0f))) edit.play_toggled = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Play or pause the clip (Space)");
    ImGui::SameLine();
    const double duration = has_clip ? clips[static_cast<size_t>(clip)].duration : 1.0;
    float at = static_cast<float>(std::clamp(state.position, 0.0, duration));
    ImGui::SetNextItemWidth(220.0f);
    if (ImGui::SliderFloat("##time", &at, 0.0f, static_cast<float>(duration), "%.2f s")) {
        state.position = at;
        edit.scrubbed = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Where in the clip (drag to scrub; Ctrl+click to type a time)");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70.0f);
    ImGui::DragFloat("speed", &state.speed, 0.01f, 0.05f, 8.0f, "%.2fx");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("1: as the clip was made; double-click to type");
    ImGui::SameLine();
    ImGui::Checkbox("loop", &state.loop);
    ImGui::EndDisabled();
    ImGui::End();
    return edit;
}

void advance_timeline(TimelineState& state, double duration, double seconds) {
    if (!state.playing || !(duration > 0)) return;
    state.position += seconds * state.speed;
    if (state.loop) {
        state.position = std::fmod(state.position, duration);
        if (state.position < 0) state.position += duration;
    } else if (state.position >= duration || state.position <= 0) {
        state.position = std::clamp(state.position, 0.0, duration);
        state.playing = false;
    }
}

}  // namespace furlab
