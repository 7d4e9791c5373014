// orientation.cpp: the model's up axis and rotation as one matrix, and back (see the
// header). Yaw, pitch and roll are glm's Y-X-Z Euler angles: yaw outermost, so a
// change of yaw always turns the model about the scene's up axis, like a turntable.
#include "geometry/orientation.hpp"

// glm keeps its Euler angle helpers in gtx, behind this switch.
#define GLM_ENABLE_EXPERIMENTAL

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>

namespace furlab {

char resolved_up_axis(UpAxis up_axis, std::string_view stated) {
    if (up_axis == UpAxis::y) return 'y';
    if (up_axis == UpAxis::z) return 'z';
    return stated == "z" ? 'z' : 'y';
}

glm::mat4 model_orientation(UpAxis up_axis, std::string_view stated, glm::vec3 rotation_degrees) {
    const glm::vec3 r = glm::radians(rotation_degrees);
    const glm::mat4 turn = glm::eulerAngleYXZ(r.x, r.y, r.z);
    // Z-up to Y-up: -90 degrees about x takes +z to +y and +y to -z (a Z-up file's
    // front, -y, then faces +z, towards the default camera).
    if (resolved_up_axis(up_axis, stated) == 'z')
        return turn * glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0));
    return turn;
}

glm::vec3 rotation_degrees(const glm::mat4& m) {
    float yaw = 0, pitch = 0, roll = 0;
    glm::extractEulerAngleYXZ(m, yaw, pitch, roll);
    return glm::degrees(glm::vec3(yaw, pitch, roll));
}

}  // namespace furlab
