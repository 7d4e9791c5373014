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

glm::vec3 pan_offset(const Camera& camera, glm::vec2 pixels, float viewport_height) {
    if (!(viewport_height > 0.0f)) return glm::vec3(0.0f);
    const glm::mat4 v = camera.view();
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
    const float per_pixel = 2.0f * camera.distance * std::tan(camera.fov_y * 0.5f) / viewport_height;
    // The scene follows the cursor, so the camera moves the other way.
    return (-pixels.x * right + pixels.y * up) * per_pixel;
}

bool sphere_in_view(const glm::mat4& view_proj, glm::vec3 center, float radius, glm::vec2 ndc_min, glm::vec2 ndc_max) {
    // Each side plane in clip space (x >= x0 * w and so on), as a world-space plane:
    // combinations of the rows of view_proj (Gribb and Hartmann).
    const glm::mat4 t = glm::transpose(view_proj);  // t[i]: row i of view_proj
    const glm::vec4 planes[] = {t[0] - ndc_min.x * t[3], ndc_max.x * t[3] - t[0], t[1] - ndc_min.y * t[3],
                                ndc_max.y * t[3] - t[1]};
    for (const glm::vec4& p : planes) {
        const float n = glm::length(glm::vec3(p));
        if (!(n > 0.0f) || (glm::dot(glm::vec3(p), center) + p.w) / n < radius) return false;
    }
    return true;
}

Camera with_clip_planes(Camera c, glm::vec3 center, float radius) {
    const float d = glm::length(c.eye() - center);
    // Half the way to the nearest point of the sphere (the eye inside it: 0.01), and
    // a radius beyond its far side: margin for the strands the wind bends.
    c.near_plane = std::max(0.01f, 0.5f * (d - radius));
    c.far_plane = std::max(c.near_plane * 2.0f, d + 2.0f * radius);
    return c;
}

Camera frame_points(std::span<const glm::vec3> points, float aspect) {
    const Camera c;
    return frame_points(points, aspect, c.yaw, c.pitch);
}

Camera frame_points(std::span<const glm::vec3> points, float aspect, float yaw, float pitch) {
    Camera c;
    c.yaw = yaw;
    c.pitch = pitch;
    if (points.empty()) return c;
    glm::vec3 lo = points.front(), hi = points.front();
    for (const glm::vec3& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    c.target = (lo + hi) * 0.5f;
    const float tan_y = std::tan(c.fov_y * 0.5f);
    const float tan_x = tan_y * aspect;
    // Camera axes at this orientation (the distance does not change them).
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
