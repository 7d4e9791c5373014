// fur_dynamics.hpp: the fur's inertia (parameters inertia, stiffness, damping): a
// lagging frame that follows the model's motion on a damped spring, so that tips trail
// behind while the model turns or moves and swing back when it stops. GL-free (the
// renderer only uploads lag()), so it is unit-tested on its own and costs the same in
// the editor and in `render --frames`. Not the bending itself: wind.glsl adds the
// drag inertia * delta(r) / length to its force vector and keeps its arc model, so a
// strand never stretches and never bends further than the arc allows.
//
// Why a lagging frame and not one spring per strand: a rigid frame has only six
// degrees of freedom (a small rotation vector phi with its rate, an offset d with its
// rate), stepped on the CPU in well under a microsecond a frame, with no per-strand
// state on the GPU; and the drag it gives at a root r (world, from the model's
// centre), delta(r) = phi x r + d, grows with the distance from the axis of a turn,
// which one global spring offset (d alone) cannot do: the outer side lags more.
//
// The spring pulls the frame towards the model (stiffness k, 1/s^2) and the still
// air drags on its absolute motion (damping c, 1/s):
//   spin' = -k phi - c spin,   phi' = spin - w      (w: the model's angular velocity)
//   vel'  = -k d   - c vel,    d'   = vel - v       (v: the velocity of its centre)
// so a steady turn trails by phi = -c w / k, and once the model stops the lag decays
// at about c/2 per second. Semi-implicit Euler in fixed steps of 1/240 s (time left
// over is carried to the next frame): the same poses and times give bit-identical
// states. A frame at rest with no lag stays exactly zero (a still model renders as
// with inertia 0), and a lag that has decayed below kRestEpsilon snaps to zero.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace furlab {

// What a frame's shaders need (world space, unscaled: the renderer multiplies by
// inertia / length). All zero: no lag.
struct MotionLag {
    glm::vec3 rotation{0.0f};  // phi, radians
    glm::vec3 offset{0.0f};    // d, model units
    glm::vec3 center{0.0f};    // the model's centre, where phi x r has r = 0

    // The lag's drag at a root `root` (world space): phi x (root - centre) + d.
    glm::vec3 at(const glm::vec3& root) const;
    bool zero() const;
    bool operator==(const MotionLag&) const = default;
};

class FurDynamics {
public:
    static constexpr double kStep = 1.0 / 240.0;
    // Below this (radians, model units, and their rates) a still model's lag is zero.
    static constexpr double kRestEpsilon = 1e-5;
    // A longer gap between two poses (a stalled editor) is simulated as this long.
    static constexpr double kMaxAdvance = 10.0;

    // At rest on `model` (a rotation and a translation): the first pose, or a jump
    // (a new model, a reset view) that should not swing the fur.
    void reset(const glm::mat4& model);
    // The model is at `model` `dt` seconds after the previous pose (reset() or
    // advance()); its motion in between is taken as uniform. Without a previous pose
    // this is reset(model).
    void advance(const glm::mat4& model, double dt, float stiffness, float damping);

    MotionLag lag() const;
    // No lag, no swing: the frame sits exactly on the model.
    bool at_rest() const;
    // How many fixed steps the last advance() took.
    int last_steps() const { return last_steps_; }

private:
    bool has_pose_ = false;
    glm::dmat3 rotation_{1.0};
    glm::dvec3 center_{0.0};
    glm::dvec3 phi_{0.0}, spin_{0.0}, offset_{0.0}, velocity_{0.0};
    double carried_ = 0.0;  // time after the last whole step, simulated next frame
    int last_steps_ = 0;
};

}  // namespace furlab
