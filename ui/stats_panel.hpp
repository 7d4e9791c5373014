// stats_panel.hpp: frame statistics for the editor: fps, frame time in ms with a
// small history plot, the GPU time of each pass of the frame, the GL renderer's name
// and the shell count. The caller measures and passes the numbers in: ui/ makes no GL
// calls.
#pragma once

#include "ui/param_panel.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace furlab {

class FrameStats {
public:
    void add(float frame_ms);
    float last_ms() const { return history_[(next_ + kSize - 1) % kSize]; }
    float mean_ms() const;
    const float* history() const { return history_.data(); }
    int offset() const { return static_cast<int>(next_); }
    static constexpr int size() { return static_cast<int>(kSize); }

private:
    static constexpr size_t kSize = 120;
    std::array<float, kSize> history_{};
    size_t next_ = 0, count_ = 0;
};

// Draws the stats window; `gl_renderer` is the GL_RENDERER string the app read,
// `preview_note` a line on how large the preview is drawn (empty: full size), and
// `adaptive` the checkbox that lets the app draw it smaller while the artist interacts.
// `rect`, when given, gets where the window is (for tests). `passes`: each pass's name
// and GPU milliseconds, in the frame's order (none: the section is left out).
using PassMs = std::vector<std::pair<std::string, float>>;
void draw_stats_window(const FrameStats& stats, const std::string& gl_renderer, int shells,
                       const std::string& preview_note, bool* adaptive, bool* open, WidgetRect* rect = nullptr,
                       const PassMs& passes = {});

}  // namespace furlab
