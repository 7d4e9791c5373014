// preview_scale.hpp: how large the editor draws its preview this frame. On software
// GL a 1280x800 frame of the default look takes about 300 ms, so orbiting the camera
// or dragging a slider would crawl at 3 fps. While the artist interacts, the preview
// is drawn smaller, sized so the frame fits `budget_ms`, and scaled up to the window;
// a moment after they stop it is drawn at full size again. A renderer that draws full
// frames within the budget (any GPU) is never reduced. Plain logic, no GL, no ImGui:
// the editor passes in what happened and the times it measured.
#pragma once

namespace furlab {

class PreviewScale {
public:
    float budget_ms = 70.0f;   // the frame time aimed at while interacting
    double settle_s = 0.35;    // full size again this long after the last interaction
    float min_scale = 0.35f;   // never smaller (each side): strands must stay strands
    bool enabled = true;

    // Called once a frame, before drawing: whether the artist is interacting now,
    // the time, and the duration of the previous frame if it drew the preview (0 if
    // it drew none: a still look is shown without drawing). Returns the scale (of each side, 1: full size) to draw this frame at, in
    // steps of 0.05 so the preview target is not reallocated every frame.
    float update(bool interacting, double now, float previous_frame_ms);

    // The frame time measured at full size (a running mean), 0 until one was seen.
    float full_frame_ms() const { return full_ms_; }

private:
    float scale_ = 1.0f;
    float full_ms_ = 0.0f;
    double last_interaction_ = -1e30;
};

}  // namespace furlab
