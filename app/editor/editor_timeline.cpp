// editor_timeline.cpp: a model's clips in the editor (ui/timeline.hpp draws the strip):
// which clip plays (the look's `animation`, a scene setting: choosing one is no
// unsaved change), play and pause (the strip's button, Space), scrubbing, and the
// look drawn at the strip's time. The strip keeps its own clock, so a paused clip
// stays while the wind blows on: the renderer poses at animation_time plus the frame's
// clock times animation_speed (renderer_skin.cpp), so the preview is drawn with the
// strip's speed (0 while paused) and animation_time set to its position less that. The look keeps the strip's time for presets,
// sessions and the export (which plays the clip from there). Also the stats window's
// motion section. Not here: skinning, or reading clips.
#include "app/editor/editor.hpp"

#include <cstdio>

namespace furlab::cli {

void Editor::draw_motion() {
    if (show_stats_) draw_motion_section(motion_.panel, motion_.cost, params_.motion.inertia > 0);
    const Skeleton& skeleton = renderer_->cpu_mesh_for(params_).skeleton;
    TimelineState& tl = motion_.timeline;
    if (skeleton.clips.empty()) {  // no clips: no strip
        if (told_.timeline_shown) test_event("timeline hidden");
        told_.timeline_shown = false;
        tl.playing = false;
        return;
    }
    if (!told_.timeline_shown) test_event("timeline shown " + std::to_string(skeleton.clips.size()) + " clips");
    told_.timeline_shown = true;
    // A look that arrived with its own time (a preset, a session, --set) moves the strip.
    if (params_.scene.animation_time != tl.look_time) {
        tl.position = params_.scene.animation_time;
        tl.look_time = params_.scene.animation_time;
    }
    if (params_.scene.animation_speed != tl.look_speed) tl.speed = tl.look_speed = params_.scene.animation_speed;
    std::vector<TimelineClip> clips;
    for (const Clip& c : skeleton.clips) clips.push_back({c.name, c.duration});
    place_next_window("Timeline");
    int clip = params_.scene.animation;
    const TimelineEdit edit = draw_timeline(tl, clips, clip);
    if (edit.clip_changed) {
        params_.scene.animation = clip;
        tl.position = 0.0;
        tl.playing = clip >= 0;
        test_event("timeline clip " + std::to_string(clip));
    }
    const bool playable = params_.scene.animation >= 0 && params_.scene.animation < static_cast<int>(clips.size());
    if ((edit.play_toggled || std::exchange(asked_.play, false)) && playable) {
        tl.playing = !tl.playing;
        char buf[64];
        std::snprintf(buf, sizeof buf, "timeline %s at %.3f", tl.playing ? "playing" : "paused", tl.position);
        test_event(buf);
    }
    if (!playable) tl.playing = false;
    if (tl.speed != params_.scene.animation_speed) params_.scene.animation_speed = tl.look_speed = tl.speed;
    // Paused or scrubbed: the look holds the strip's time (while playing it would be
    // a new value every frame).
    if (!tl.playing && params_.scene.animation_time != static_cast<float>(tl.position)) {
        params_.scene.animation_time = static_cast<float>(tl.position);
        tl.look_time = params_.scene.animation_time;
    }
}

Look Editor::at_clip_time(Look shown, double clock) const {
    const TimelineState& tl = motion_.timeline;
    if (shown.scene.animation < 0) return shown;
    // Paused: speed 0, so the pose holds and the fur hangs still (its drag is the
    // clip's motion, renderer_skin.cpp).
    shown.scene.animation_speed = tl.playing ? tl.speed : 0.0f;
    shown.scene.animation_time = static_cast<float>(tl.position - clock * shown.scene.animation_speed);
    return shown;
}

}  // namespace furlab::cli
