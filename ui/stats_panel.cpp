// stats_panel.cpp: frame statistics window (see header).
#include "ui/stats_panel.hpp"

#include <imgui.h>

namespace furlab {

void FrameStats::add(float ms) {
    history_[next_] = ms;
    next_ = (next_ + 1) % kSize;
    if (count_ < kSize) ++count_;
}

float FrameStats::mean_ms() const {
    if (count_ == 0) return 0.0f;
    float sum = 0;
    for (size_t i = 0; i < count_; ++i) sum += history_[(next_ + kSize - 1 - i) % kSize];
    return sum / static_cast<float>(count_);
}

void draw_stats_window(const FrameStats& stats, const std::string& gl_renderer, int shells,
                       const std::string& preview_note, bool* adaptive, bool* open, WidgetRect* rect,
                       const PassMs& passes) {
    // Where it goes is the editor's (a corner the model does not use).
    ImGui::SetNextWindowBgAlpha(0.6f);
    const bool shown = ImGui::Begin("Stats (F2)", open, ImGuiWindowFlags_AlwaysAutoResize);
    if (rect) *rect = WidgetRect::of_current_window();
    if (!shown) {
        ImGui::End();
        return;
    }
    float mean = stats.mean_ms();
    ImGui::Text("%.1f fps   %.1f ms / frame", mean > 0 ? 1000.0f / mean : 0.0f, mean);
    ImGui::PlotLines("##frame-ms", stats.history(), FrameStats::size(), stats.offset(), "frame ms", 0.0f,
                     mean * 2.5f + 1.0f, ImVec2(240, 48));
    if (!passes.empty()) {
        // What each pass costs, as a share of their sum: where a look's time goes.
        float total = 0;
        for (const auto& [name, ms] : passes) total += ms;
        ImGui::TextDisabled("time by pass (one frame in eight, each pass finished)");
        for (const auto& [name, ms] : passes) {
            ImGui::Text("  %-18s %6.2f ms", name.c_str(), ms);
            ImGui::SameLine();
            ImGui::ProgressBar(total > 0 ? ms / total : 0.0f, ImVec2(80, 0), "");
        }
    }
    ImGui::Text("%s", gl_renderer.c_str());
    ImGui::Text("%d shells", shells);
    ImGui::Checkbox("smaller preview while interacting", adaptive);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("When full frames are slow (software GL), draw the preview smaller while you drag,\n"
                          "orbit or type, and at full size again as soon as you stop");
    if (!preview_note.empty()) ImGui::TextDisabled("%s", preview_note.c_str());
    ImGui::End();
}

}  // namespace furlab
