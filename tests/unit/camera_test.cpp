// camera_test.cpp: the camera maths the editor's view uses (renderer/camera.hpp, no
// GL): a pan keeps the point under the cursor at the target's depth under the cursor
// whatever the distance, field of view, turn or shift; a sphere is in view or
// reaches past it, for the whole view and for a part of it.
#include "renderer/camera.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

using namespace furlab;

namespace {
// Where world point `p` is drawn in a width x height viewport, in pixels (y down).
glm::vec2 on_screen(const Camera& c, glm::vec3 p, float width, float height) {
    const glm::vec4 clip = c.projection(width / height) * c.view() * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x + 1.0f) * 0.5f * width, (1.0f - ndc.y) * 0.5f * height};
}
}  // namespace

TEST(CameraPan, ThePointUnderTheCursorStaysUnderIt) {
    for (float distance : {0.5f, 3.2f, 20.0f})
        for (float fov : {0.4f, 0.8f, 1.2f}) {
            Camera c;
            c.distance = distance;
            c.fov_y = fov;
            c.yaw = 1.1f;
            c.pitch = -0.4f;
            c.shift = glm::vec2(-0.3f, 0.0f);
            c.target = glm::vec3(0.2f, -0.1f, 0.3f);
            const glm::vec3 under = c.target;  // the cursor on the target, at its depth
            const glm::vec2 before = on_screen(c, under, 1280, 800);
            const glm::vec2 drag(150.0f, -40.0f);
            c.target += pan_offset(c, drag, 800.0f);
            const glm::vec2 after = on_screen(c, under, 1280, 800);
            EXPECT_NEAR(after.x - before.x, drag.x, 0.05f) << distance << " " << fov;
            EXPECT_NEAR(after.y - before.y, drag.y, 0.05f) << distance << " " << fov;
        }
}

TEST(CameraPan, NoViewportNoMove) {
    EXPECT_EQ(pan_offset(Camera{}, glm::vec2(10.0f), 0.0f), glm::vec3(0.0f));
}

TEST(SphereInView, AFramedSphereIsInAndAGrownOneReachesPast) {
    std::vector<glm::vec3> points;
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j <= 32; ++j) {
            const float a = i * 6.2831853f / 64, b = j * 3.1415926f / 32;
            points.emplace_back(std::sin(b) * std::cos(a), std::cos(b), std::sin(b) * std::sin(a));
        }
    const Camera c = frame_points(points, 1.6f);
    const glm::mat4 vp = c.projection(1.6f) * c.view();
    EXPECT_TRUE(sphere_in_view(vp, glm::vec3(0.0f), 1.0f));
    EXPECT_FALSE(sphere_in_view(vp, glm::vec3(0.0f), 1.2f)) << "longer fur reaches past the 6% margin";
    // Moved aside, or in only the left half of the view: past its edge.
    EXPECT_FALSE(sphere_in_view(vp, glm::vec3(1.0f, 0.0f, 0.0f) * glm::inverse(glm::mat3(c.view())), 1.0f));
    EXPECT_FALSE(sphere_in_view(vp, glm::vec3(0.0f), 1.0f, glm::vec2(-1.0f), glm::vec2(0.0f, 1.0f)));
    EXPECT_TRUE(sphere_in_view(vp, glm::vec3(0.0f), 0.15f, glm::vec2(-0.2f), glm::vec2(0.2f)));
}
