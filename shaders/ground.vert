#version 330 core
// ground.vert: the shadow-catching ground (Scene's ground; renderer/renderer_ground.cpp):
// a square on the horizontal plane under the model, from the unit square's corners.

#include "blocks.glsl"

layout(location = 0) in vec2 a_corner;  // -1..1

uniform vec3 u_ground_center;  // world space, the plane's height
uniform float u_ground_half;   // half the square's side

out vec3 v_world;

void main() {
    v_world = u_ground_center + vec3(a_corner.x, 0.0, a_corner.y) * u_ground_half;
    gl_Position = u_view_proj * vec4(v_world, 1.0);
}
