// camera.hpp: an orbit camera (yaw, pitch, distance around a target) and the model
// rotation, turned into the matrices the passes use. Plain maths, no GL.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace furlab {

struct Camera {
    glm::vec3 target{0.0f};
    float yaw = 0.35f;       // radians, around +y
    float pitch = 0.25f;     // radians, up from the horizon
    float distance = 3.2f;
    float fov_y = 0.8f;      // radians
    float near_plane = 0.05f;
    float far_plane = 100.0f;

    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
};

// A camera that frames a model of bounding radius `radius` about `center` (fur
// included by the caller), filling most of the shorter image side.
Camera frame_model(glm::vec3 center, float radius, float aspect);

}  // namespace furlab
