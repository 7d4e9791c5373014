// editor_motion.cpp: the Editor's motion: the turntable spins the model (Shift+drag,
// in editor_input.cpp, turns it by hand through model_rotation), and the fur's inertia
// simulation (geometry/fur_dynamics.hpp) follows the model's whole pose (the
// turntable's turn and the look's orientation) from frame to frame, timed
// with a steady clock for the stats window. Not the drawing: draw_preview passes the
// simulation's lag to the renderer.
#include "app/editor/editor.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <chrono>

namespace furlab::cli {

void Editor::update_motion(double now) {
    Motion& m = motion_;
    const double dt = m.last_time < 0 ? 0.0 : now - m.last_time;
    m.last_time = now;
    // The clip plays on with the clock (editor_timeline.cpp draws the strip).
    const Skeleton& skeleton = renderer_->cpu_mesh_for(params_).skeleton;
    if (params_.scene.animation >= 0 && params_.scene.animation < static_cast<int>(skeleton.clips.size()))
        advance_timeline(m.timeline, skeleton.clips[static_cast<size_t>(params_.scene.animation)].duration, dt);
    if (m.panel.turntable && dt > 0) {
        const float turn = glm::radians(m.panel.degrees_per_second) * static_cast<float>(dt);
        view_.model = glm::rotate(glm::mat4(1.0f), turn, glm::vec3(0.0f, 1.0f, 0.0f)) * view_.model;
    }
    const glm::mat4 pose = view_.model * renderer_->orientation(params_);
    if (params_.motion.inertia <= 0 || model_key(params_) != m.model) {
        // Off, or another model: the fur sits on the model, ready to lag from here.
        m.dynamics.reset(pose);
        m.model = model_key(params_);
        m.cost = MotionCost{};
        if (told_.motion_lagging) test_event("motion settled");
        told_.motion_lagging = false;
        if (params_.motion.inertia <= 0) return;
    }
    const auto start = std::chrono::steady_clock::now();
    m.dynamics.advance(pose, dt, params_.motion.stiffness, params_.motion.damping);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    m.cost.mean_us = running_mean(m.cost.mean_us, us, m.cost.steps == 0 && m.cost.last_us == 0);
    m.cost.last_us = us;
    m.cost.steps = m.dynamics.last_steps();
    // For the window tests: the fur starts to lag, and is back on the model.
    if (m.dynamics.at_rest() == told_.motion_lagging) {
        told_.motion_lagging = !told_.motion_lagging;
        test_event(told_.motion_lagging ? "motion lagging" : "motion settled");
    }
}


}  // namespace furlab::cli
