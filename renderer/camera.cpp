// camera.cpp: orbit camera maths and model framing.
#include "renderer/camera.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace furlab {

glm::vec3 Camera::eye() const {
    glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return target + dir * distance;
}

glm::mat4 Camera::view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }

glm::mat4 Camera::projection(float aspect) const {
    glm::mat4 shifted(1.0f);
    shifted[3] = glm::vec4(shift, 0.0f, 1.0f);  // added after the divide by w
    return shifted * glm::perspective(fov_y, aspect, near_plane, far_plane);
}

Camera frame_points(std::span<const glm::vec3> points, float aspect) {
    Camera c;
    if (points.empty()) return c;
    glm::vec3 lo = points.front(), hi = points.front();
    for (const glm::vec3& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    c.target = (lo + hi) * 0.5f;
    const float tan_y = std::tan(c.fov_y * 0.5f);
    const float tan_x = tan_y * aspect;
    // Camera axes at the default orientation (the distance does not change them).
    c.distance = 1.0f;
    const glm::mat4 view = c.view();
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
    const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
    const glm::vec3 back(view[0][2], view[1][2], view[2][2]);
    float distance = 0.0f, reach = 0.0f;
    for (const glm::vec3& p : points) {
        glm::vec3 d = p - c.target;
        float x = std::abs(glm::dot(d, right)), y = std::abs(glm::dot(d, up)), z = glm::dot(d, back);
        // A point at depth z towards the camera is inside the frustum when
        // (distance - z) * tan >= its offset from the view axis.
        distance = std::max({distance, z + x / tan_x, z + y / tan_y});
        reach = std::max(reach, glm::length(d));
    }
    c.distance = distance * 1.06f;  // margin for the silhouette and fur tips
    c.near_plane = std::max(0.01f, c.distance - reach * 2.0f);
    c.far_plane = c.distance + reach * 2.0f;
    return c;
}

}  // namespace furlab
