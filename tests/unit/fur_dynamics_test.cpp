// fur_dynamics_test.cpp: the lagging frame of the fur's inertia on its own (no GL):
// a still model has no lag at all, a turn trails by damping/stiffness times its speed
// and more on the outer side, a move trails its direction, the lag swings back and is
// exactly zero within a bounded number of steps after the motion stops, and the same
// poses give bit-identical states.
#include "geometry/fur_dynamics.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace furlab;

namespace {

constexpr float kStiffness = 120.0f, kDamping = 6.0f;

glm::mat4 turned(double radians) {
    return glm::rotate(glm::mat4(1.0f), static_cast<float>(radians), glm::vec3(0.0f, 1.0f, 0.0f));
}

// Turns at `speed` rad/s for `frames` frames at `fps`, from `angle` on; returns the angle reached.
double turn(FurDynamics& d, double angle, double speed, int frames, double fps) {
    for (int i = 0; i < frames; ++i) {
        angle += speed / fps;
        d.advance(turned(angle), 1.0 / fps, kStiffness, kDamping);
    }
    return angle;
}

bool same_bits(const MotionLag& a, const MotionLag& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(FurDynamics, StillModelHasNoLagAtAll) {
    FurDynamics d;
    const glm::mat4 pose = glm::translate(turned(0.7), glm::vec3(0.3f, -0.2f, 1.0f));
    d.reset(pose);
    for (int i = 0; i < 100; ++i) d.advance(pose, 1.0 / 60.0, kStiffness, kDamping);
    EXPECT_TRUE(d.at_rest());
    EXPECT_TRUE(d.lag().zero());
    EXPECT_EQ(d.lag().rotation, glm::vec3(0.0f));
    EXPECT_EQ(d.lag().offset, glm::vec3(0.0f));
    // Without a previous pose, the first advance only takes the pose.
    FurDynamics fresh;
    fresh.advance(turned(2.0), 1.0 / 24.0, kStiffness, kDamping);
    EXPECT_TRUE(fresh.at_rest());
}

TEST(FurDynamics, SteadyTurnTrailsByDampingOverStiffnessTimesSpeed) {
    FurDynamics d;
    d.reset(turned(0.0));
    const double speed = 1.5;  // rad/s about +y
    turn(d, 0.0, speed, 24 * 6, 24.0);
    const MotionLag lag = d.lag();
    EXPECT_FALSE(d.at_rest());
    // Trailing: the frame's rotation is behind the turn, about the same axis.
    EXPECT_NEAR(lag.rotation.y, -kDamping * speed / kStiffness, 0.02 * kDamping * speed / kStiffness);
    EXPECT_NEAR(lag.rotation.x, 0.0, 1e-6);
    EXPECT_NEAR(lag.rotation.z, 0.0, 1e-6);
    // The outer side lags more: the drag grows with the distance from the axis,
    // which no single offset for the whole coat can do; on the axis it is zero.
    const float near = glm::length(lag.at({0.5f, 0.3f, 0.0f})), far = glm::length(lag.at({1.0f, -0.4f, 0.0f}));
    EXPECT_NEAR(far, 2.0f * near, 1e-6f);
    EXPECT_NEAR(glm::length(lag.at({0.0f, 0.9f, 0.0f})), 0.0f, 1e-7f);
    // Against the motion: a point on +x moves towards -z when turning about +y, so
    // its tip trails towards +z.
    EXPECT_GT(lag.at({1.0f, 0.0f, 0.0f}).z, 0.0f);
}

TEST(FurDynamics, MoveTrailsItsDirection) {
    FurDynamics d;
    d.reset(glm::mat4(1.0f));
    for (int i = 1; i <= 48; ++i)
        d.advance(glm::translate(glm::mat4(1.0f), glm::vec3(0.05f * i, 0.0f, 0.0f)), 1.0 / 24.0, kStiffness, kDamping);
    const MotionLag lag = d.lag();
    EXPECT_LT(lag.offset.x, 0.0f);
    EXPECT_EQ(lag.rotation, glm::vec3(0.0f));
    // A move drags every root alike.
    EXPECT_FLOAT_EQ(lag.at({1, 0, 0}).x, lag.at({-1, 0.5f, 0.2f}).x);
    EXPECT_FLOAT_EQ(lag.center.x, 0.05f * 48);
}

TEST(FurDynamics, LagSwingsBackAndSettlesInBoundedSteps) {
    FurDynamics d;
    d.reset(turned(0.0));
    const double angle = turn(d, 0.0, 2.0, 24, 24.0);
    ASSERT_LT(d.lag().rotation.y, 0.0f);
    // Stopped: the lag swings past zero (damping well below critical) and settles.
    bool overshot = false;
    int frames = 0;
    while (!d.at_rest() && frames < 24 * 30) {
        d.advance(turned(angle), 1.0 / 24.0, kStiffness, kDamping);
        overshot |= d.lag().rotation.y > 1e-3f;
        ++frames;
    }
    EXPECT_TRUE(overshot) << "the tips swing back past the rest position";
    EXPECT_TRUE(d.at_rest());
    // About ln(lag / 1e-5) / (damping / 2) seconds: 0.1 -> 1e-5 at 3/s is 3.1 s.
    EXPECT_LE(frames, 24 * 5) << "settled after " << frames << " frames";
    EXPECT_GE(frames, 24 * 1);
    EXPECT_TRUE(d.lag().zero());
    // Once at rest it stays exactly so.
    d.advance(turned(angle), 1.0 / 24.0, kStiffness, kDamping);
    EXPECT_TRUE(d.at_rest());
    // More damping settles sooner.
    FurDynamics stiff;
    stiff.reset(turned(0.0));
    const double a2 = turn(stiff, 0.0, 2.0, 24, 24.0);
    int frames2 = 0;
    while (!stiff.at_rest() && frames2 < 24 * 30) {
        stiff.advance(turned(a2), 1.0 / 24.0, kStiffness, 30.0f);
        ++frames2;
    }
    EXPECT_LT(frames2, frames);
}

TEST(FurDynamics, FixedStepsMakeRunsBitIdentical) {
    FurDynamics a, b;
    a.reset(turned(0.0));
    b.reset(turned(0.0));
    turn(a, 0.0, 1.3, 50, 24.0);
    turn(b, 0.0, 1.3, 50, 24.0);
    EXPECT_TRUE(same_bits(a.lag(), b.lag()));
    // 1/24 s is ten steps of 1/240 s, not nine and a carry.
    EXPECT_EQ(a.last_steps(), 10);
    // Frames shorter than a step carry their time over: 1/480 s twice is one step.
    FurDynamics c;
    c.reset(turned(0.0));
    c.advance(turned(0.001), 1.0 / 480.0, kStiffness, kDamping);
    EXPECT_EQ(c.last_steps(), 0);
    c.advance(turned(0.002), 1.0 / 480.0, kStiffness, kDamping);
    EXPECT_EQ(c.last_steps(), 1);
    // A stalled frame is simulated as at most kMaxAdvance.
    c.advance(turned(0.002), 100.0, kStiffness, kDamping);
    EXPECT_LE(c.last_steps(), static_cast<int>(FurDynamics::kMaxAdvance / FurDynamics::kStep) + 1);
}
