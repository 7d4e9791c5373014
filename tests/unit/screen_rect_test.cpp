// screen_rect_test.cpp: the post passes' scissor rectangle (renderer/screen_rect)
// must hold every pixel the box can cover, and be smaller than the frame when the
// model is.
#include "renderer/camera.hpp"
#include "renderer/screen_rect.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <random>

using namespace furlab;

namespace {

bool contains(const PixelRect& r, float px, float py) {
    return px >= static_cast<float>(r.x) && px <= static_cast<float>(r.x + r.width) &&
           py >= static_cast<float>(r.y) && py <= static_cast<float>(r.y + r.height);
}

}  // namespace

TEST(ScreenRect, HoldsEveryPointOfTheBoxAndNoMore) {
    const int w = 640, h = 480;
    Camera cam;
    const glm::mat4 clip = cam.projection(float(w) / h) * cam.view();
    const glm::vec3 lo(-1.12f), hi(1.12f);
    PixelRect r = projected_box(lo, hi, clip, w, h);
    ASSERT_FALSE(r.empty());
    EXPECT_LT(r.width * r.height, w * h) << "a model in the middle of the frame must not need all of it";
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 20000; ++i) {
        glm::vec3 p = lo + (hi - lo) * glm::vec3(u(rng), u(rng), u(rng));
        glm::vec4 c = clip * glm::vec4(p, 1.0f);
        float px = (c.x / c.w * 0.5f + 0.5f) * w, py = (c.y / c.w * 0.5f + 0.5f) * h;
        if (px < 0 || py < 0 || px > w || py > h) continue;
        ASSERT_TRUE(contains(r, px, py)) << px << "," << py;
    }
    // Tight: the corners reach the rectangle's sides within the slack.
    PixelRect inner = r.grown(-2, -2, w, h);
    bool reaches_side = false;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 p((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
        glm::vec4 c = clip * glm::vec4(p, 1.0f);
        float px = (c.x / c.w * 0.5f + 0.5f) * w, py = (c.y / c.w * 0.5f + 0.5f) * h;
        reaches_side |= !contains(inner, px, py);
    }
    EXPECT_TRUE(reaches_side);
}

TEST(ScreenRect, BoxAroundTheEyeGivesTheWholeFrame) {
    Camera cam;
    cam.distance = 0.5f;  // inside the box
    const glm::mat4 clip = cam.projection(1.0f) * cam.view();
    PixelRect r = projected_box(glm::vec3(-1), glm::vec3(1), clip, 100, 80);
    EXPECT_EQ(r.x, 0);
    EXPECT_EQ(r.y, 0);
    EXPECT_EQ(r.width, 100);
    EXPECT_EQ(r.height, 80);
}

TEST(ScreenRect, BoxOffScreenIsEmptyAndGrowingClips) {
    Camera cam;
    cam.yaw = 0.0f;  // looking along the z axis: a box far along x is in front but off to the side
    cam.pitch = 0.0f;
    const glm::mat4 clip = cam.projection(1.0f) * cam.view() * glm::translate(glm::mat4(1.0f), glm::vec3(50, 0, 0));
    EXPECT_TRUE(projected_box(glm::vec3(-0.1f), glm::vec3(0.1f), clip, 100, 80).empty());
    PixelRect r{90, 5, 8, 10};
    PixelRect g = r.grown(5, 10, 100, 80);
    EXPECT_EQ(g.x, 85);
    EXPECT_EQ(g.y, 0);
    EXPECT_EQ(g.width, 15);
    EXPECT_EQ(g.height, 25);
}

TEST(ScreenRect, BallHoldsEveryPointOfTheBallAndIsTighterThanItsBox) {
    const int w = 640, h = 480;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (float yaw : {0.0f, 0.35f, 1.3f})
        for (glm::vec3 c : {glm::vec3(0.0f), glm::vec3(0.9f, -0.4f, 0.2f)})
        for (glm::vec2 shift : {glm::vec2(0.0f), glm::vec2(0.4f, -0.2f)}) {  // the editor's off-centre view
            Camera cam;
            cam.yaw = yaw;
            cam.shift = shift;
            const glm::mat4 proj = cam.projection(float(w) / h), view = cam.view();
            const float radius = 1.12f;
            const glm::vec3 cv = glm::vec3(view * glm::vec4(c, 1.0f));
            PixelRect ball = projected_ball(cv, radius, proj, w, h);
            PixelRect box = projected_box(c - glm::vec3(radius), c + glm::vec3(radius), proj * view, w, h);
            ASSERT_FALSE(ball.empty());
            EXPECT_LT(ball.width * ball.height, box.width * box.height);
            for (int i = 0; i < 20000; ++i) {
                glm::vec3 d(u(rng), u(rng), u(rng));
                if (glm::length(d) > 1.0f) continue;
                glm::vec4 q = proj * view * glm::vec4(c + d * radius, 1.0f);
                float px = (q.x / q.w * 0.5f + 0.5f) * w, py = (q.y / q.w * 0.5f + 0.5f) * h;
                if (px < 0 || py < 0 || px > w || py > h) continue;
                ASSERT_TRUE(contains(ball, px, py)) << "yaw " << yaw << ": " << px << "," << py;
            }
            // Tight: the ball's outline reaches within two pixels of each side.
            float min_x = 1e9f, max_x = -1e9f;
            for (int i = 0; i < 20000; ++i) {
                glm::vec3 d = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1e-6f));
                glm::vec4 q = proj * view * glm::vec4(c + d * radius, 1.0f);
                float px = (q.x / q.w * 0.5f + 0.5f) * w;
                min_x = std::min(min_x, px);
                max_x = std::max(max_x, px);
            }
            if (min_x > 0) {
                EXPECT_LT(min_x - static_cast<float>(ball.x), 3.0f);
            }
            if (max_x < w) {
                EXPECT_LT(static_cast<float>(ball.x + ball.width) - max_x, 3.0f);
            }
        }
}

TEST(ScreenRect, EyeInsideTheBallGivesTheWholeFrame) {
    Camera cam;
    PixelRect r = projected_ball(glm::vec3(0, 0, -0.5f), 1.0f, cam.projection(1.0f), 64, 48);
    EXPECT_EQ(r.width, 64);
    EXPECT_EQ(r.height, 48);
    EXPECT_TRUE(intersect(r, PixelRect{70, 0, 5, 5}).empty());
    PixelRect both = intersect(r, PixelRect{10, 20, 100, 5});
    EXPECT_EQ(both.x, 10);
    EXPECT_EQ(both.width, 54);
    EXPECT_EQ(both.height, 5);
}
