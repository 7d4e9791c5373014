// camera.hpp: an orbit camera (yaw, pitch, distance around a target) and the model
// rotation, turned into the matrices the passes use. Plain maths, no GL.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace furlab {

struct Camera {
    glm::vec3 target{0.0f};
    float yaw = 0.35f;       // radians, around +y
    float pitch = 0.25f;     // radians, up from the horizon
    float distance = 3.2f;
    float fov_y = 0.8f;      // radians
    float near_plane = 0.05f;
    float far_plane = 100.0f;
    // Where the target appears on screen, in normalised device coordinates (0, 0:
    // the middle). A shift of the image, not a turn of the camera: the perspective is
    // the same, the editor uses it to centre the model in the part of the window its
    // panels leave free.
    glm::vec2 shift{0.0f};

    bool operator==(const Camera&) const = default;

    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
};

// How far the camera (target and eye together) moves for a pan by `pixels` (x right,
// y down, as the mouse moves) in a viewport `viewport_height` pixels tall: the point
// under the cursor at the target's depth stays under it (one pixel there is
// 2 * distance * tan(fov_y / 2) / viewport_height world units).
glm::vec3 pan_offset(const Camera& camera, glm::vec2 pixels, float viewport_height);

// Whether a sphere (world `center`, `radius`) lies wholly inside the part of the view
// `view_proj` sees that is between ndc_min and ndc_max in normalised device
// coordinates (the whole view: -1 to 1), on its side and top and bottom planes (near
// and far are not checked: the framing sets them around the model).
bool sphere_in_view(const glm::mat4& view_proj, glm::vec3 center, float radius, glm::vec2 ndc_min = glm::vec2(-1.0f),
                    glm::vec2 ndc_max = glm::vec2(1.0f));

// `c` with its near and far planes around a sphere (world `center`, `radius`: the
// model with its fur) wherever the camera is: every draw sets them so, so that a
// zoom by hand never clips the model and two cameras at the same place (the editor's,
// the command line's) give the same depths, whatever framing each started from.
Camera with_clip_planes(Camera c, glm::vec3 center, float radius);

// A camera at the default yaw and pitch, aimed at the centre of the points' box,
// just far enough that every point (the model's vertices pushed out by the fur
// length) lies inside both the vertical and the horizontal field of view, plus a
// small margin. Exact for the points, so round and flat models both fill the frame.
Camera frame_points(std::span<const glm::vec3> points, float aspect);
// The same from the direction `yaw`, `pitch` (radians) instead of the default one.
Camera frame_points(std::span<const glm::vec3> points, float aspect, float yaw, float pitch);

}  // namespace furlab
