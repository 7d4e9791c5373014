// motion_panel.hpp: the editor's motion controls and numbers: the Turntable toggle
// and its speed (the editor spins the model itself, so the fur's inertia has motion
// to follow), and the inertia simulation's cost per frame, shown in the stats window.
// The editor measures and steps; ui/ makes no GL calls and owns no simulation.
#pragma once

namespace furlab {

struct MotionPanelState {
    bool turntable = false;        // spin the model about the world's up axis
    float degrees_per_second = 45.0f;
};

// The simulation's cost, measured by the caller with a steady clock.
struct MotionCost {
    double last_us = 0;  // the last frame's step, microseconds
    double mean_us = 0;  // a running mean over recent frames
    int steps = 0;       // fixed steps the last frame took
};

// Adds the motion section to the stats window ("Stats (F2)"): drawn after
// draw_stats_window in the same frame, it appends to that window rather than opening
// another (so the layout keeps its windows).
void draw_motion_section(MotionPanelState& state, const MotionCost& cost, bool inertia_on);

// The running mean MotionCost keeps: `mean` moved a tenth of the way to `sample`
// (the first sample is taken as it is).
double running_mean(double mean, double sample, bool first);

}  // namespace furlab
