// fur_dynamics.cpp: the lagging frame's fixed-step integration (see header).
#include "geometry/fur_dynamics.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace furlab {
namespace {

// The rotation vector (axis times angle, the short way round) of a rotation matrix.
glm::dvec3 rotation_vector(const glm::dmat3& r) {
    glm::dquat q = glm::quat_cast(r);
    if (q.w < 0.0) q = -q;
    const glm::dvec3 v(q.x, q.y, q.z);
    const double s = glm::length(v);
    if (s < 1e-15) return 2.0 * v;  // the limit of angle/sin(angle/2) * v
    return v * (2.0 * std::atan2(s, q.w) / s);
}

bool small(const glm::dvec3& v) {
    return std::abs(v.x) < FurDynamics::kRestEpsilon && std::abs(v.y) < FurDynamics::kRestEpsilon &&
           std::abs(v.z) < FurDynamics::kRestEpsilon;
}

}  // namespace

glm::vec3 MotionLag::at(const glm::vec3& root) const { return glm::cross(rotation, root - center) + offset; }

bool MotionLag::zero() const {
    return rotation == glm::vec3(0.0f) && offset == glm::vec3(0.0f);
}

void FurDynamics::reset(const glm::mat4& model) {
    *this = FurDynamics{};
    has_pose_ = true;
    rotation_ = glm::dmat3(glm::mat3(model));
    center_ = glm::dvec3(glm::vec3(model[3]));
}

void FurDynamics::advance(const glm::mat4& model, double dt, float stiffness, float damping) {
    last_steps_ = 0;
    if (!has_pose_) {
        reset(model);
        return;
    }
    const glm::dmat3 rotation{glm::mat3(model)};
    const glm::dvec3 center{glm::vec3(model[3])};
    if (!(dt > 0.0)) {
        // No time passed: a jump, taken as it is (no motion can be measured).
        rotation_ = rotation;
        center_ = center;
        return;
    }
    // The motion between the two poses, spread evenly over dt (world space).
    const glm::dvec3 w = rotation_vector(rotation * glm::transpose(rotation_)) / dt;
    const glm::dvec3 v = (center - center_) / dt;
    rotation_ = rotation;
    center_ = center;
    const bool moving = w != glm::dvec3(0.0) || v != glm::dvec3(0.0);

    const double k = stiffness, c = damping;
    carried_ += std::min(dt, kMaxAdvance);
    // Whole steps only; a step counts when the time is within a rounding error of it
    // (10 steps of 1/240 s for a frame at 24 fps, not 9 and a carry).
    const int steps = static_cast<int>(std::floor(carried_ / kStep + 1e-9));
    carried_ = std::max(0.0, carried_ - steps * kStep);
    for (int i = 0; i < steps; ++i) {
        spin_ += kStep * (-k * phi_ - c * spin_);
        phi_ += kStep * (spin_ - w);
        velocity_ += kStep * (-k * offset_ - c * velocity_);
        offset_ += kStep * (velocity_ - v);
    }
    last_steps_ = steps;
    if (!moving && small(phi_) && small(spin_) && small(offset_) && small(velocity_)) {
        phi_ = spin_ = offset_ = velocity_ = glm::dvec3(0.0);
    }
}

MotionLag FurDynamics::lag() const {
    MotionLag l;
    l.rotation = glm::vec3(phi_);
    l.offset = glm::vec3(offset_);
    l.center = glm::vec3(center_);
    return l;
}

bool FurDynamics::at_rest() const {
    const glm::dvec3 zero(0.0);
    return phi_ == zero && spin_ == zero && offset_ == zero && velocity_ == zero;
}

}  // namespace furlab
