// camera.cpp: orbit camera maths and model framing.
#include "renderer/camera.hpp"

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
    return glm::perspective(fov_y, aspect, near_plane, far_plane);
}

Camera frame_model(glm::vec3 center, float radius, float aspect) {
    Camera c;
    c.target = center;
    // The bounding sphere must fit the narrower of the two fields of view, with a
    // margin so the fur tips and silhouette are not cut.
    float half_fov = c.fov_y * 0.5f;
    if (aspect < 1.0f) half_fov = std::atan(std::tan(half_fov) * aspect);
    c.distance = radius * 1.12f / std::sin(half_fov);
    c.near_plane = std::max(0.01f, c.distance - radius * 3.0f);
    c.far_plane = c.distance + radius * 3.0f;
    return c;
}

}  // namespace furlab
