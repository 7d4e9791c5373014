// timeline.hpp: the strip under the preview that plays a model's clips: which clip
// (or the bind pose), play and pause (Space), a scrub bar over the clip's length, the
// speed, and whether it loops. It is shown only for a model that has clips. The
// editor owns the clock and draws the frames (editor_timeline.cpp); ui/ makes no GL
// calls and knows nothing of skeletons but each clip's name and length.
#pragma once

#include <string>
#include <vector>

namespace furlab {

struct TimelineState {
    bool playing = false;
    double position = 0.0;  // seconds into the clip
    float speed = 1.0f;     // 1: as the clip was made
    bool loop = true;       // at the end: back to the start, or stop there
    // The look's animation_time as the strip last wrote or read it: a look loaded with
    // another (a preset, a session) moves the strip there.
    float look_time = -1.0f;
    float look_speed = -1.0f;  // the same for its animation_speed
};

struct TimelineClip {
    std::string name;
    double duration;  // seconds, > 0
};

// What the artist did in the strip this frame.
struct TimelineEdit {
    bool clip_changed = false;  // `clip` holds the new choice (-1: the bind pose)
    bool play_toggled = false;
    bool scrubbed = false;      // `position` was dragged
};

// The window "Timeline", at its place (the editor's layout), for `clips`; `clip` is
// the look's animation (-1: the bind pose).
TimelineEdit draw_timeline(TimelineState& state, const std::vector<TimelineClip>& clips, int& clip);

// Moves a playing timeline on by `seconds` of the clock, at its speed: looped, or held
// at the end and paused there. A paused one stays.
void advance_timeline(TimelineState& state, double duration, double seconds);

}  // namespace furlab
