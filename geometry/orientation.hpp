// orientation.hpp: how a model stands in the scene. The look's up_axis turns the
// file's up axis to +y (Blender's STL and PLY are Z-up), and model_rotation then
// turns it by yaw (about +y), pitch (about x) and roll (about z), in degrees. Every
// render applies this before the editor's own turn (the turntable), and the framing
// frames the turned model. Plain maths: no GL, no files.
#pragma once

#include "params/fur_params.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string_view>

namespace furlab {

// The axis that points up: "y" or "z", `up_axis` resolved against what the file
// states (`stated`: "y", "z" or "" for nothing; "file" with nothing is y).
char resolved_up_axis(UpAxis up_axis, std::string_view stated);

// The model's matrix before the editor's turn: a rotation only (the shaders turn
// normals with its upper 3x3).
glm::mat4 model_orientation(UpAxis up_axis, std::string_view stated, glm::vec3 rotation_degrees);

// The yaw, pitch and roll, in degrees, of the rotation `m` (the inverse of the
// rotation part of model_orientation with up y): what Shift+drag stores after turning
// the model by a drag about the world's axes. Yaw and roll in -180..180, pitch in
// -90..90.
glm::vec3 rotation_degrees(const glm::mat4& m);

}  // namespace furlab
