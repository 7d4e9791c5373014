#version 330 core
// shell.vert: places one vertex of the base surface (pass 0) or of shell layer
// `u_first_layer + gl_InstanceID` (pass 1). A shell is the surface pushed out along
// its normal by length * layer / shells. The layer goes to the fragment shader as a
// flat varying rather than a uniform: all shells are one instanced draw.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;   // xyz tangent along +s, w handedness
layout(location = 3) in vec2 a_uv;

uniform mat4 u_model_matrix;
uniform mat4 u_view_proj;
uniform int u_pass;          // 0: base surface, 1: shells
uniform int u_first_layer;   // layer of instance 0
uniform int u_shells;        // total number of shells N
uniform float u_length;      // fur length

out vec3 v_world_pos;
out vec3 v_normal;
out vec3 v_tangent;
out vec3 v_binormal;
out vec2 v_uv;
flat out float v_layer;

void main() {
    float layer = u_pass == 0 ? 0.0 : float(u_first_layer + gl_InstanceID);
    float height = u_length * layer / float(max(u_shells, 1));
    vec3 p = a_position + a_normal * height;

    mat3 normal_matrix = mat3(u_model_matrix);  // rotations only: no inverse-transpose needed
    vec4 world = u_model_matrix * vec4(p, 1.0);
    v_world_pos = world.xyz;
    v_normal = normal_matrix * a_normal;
    v_tangent = normal_matrix * a_tangent.xyz;
    v_binormal = a_tangent.w * cross(v_normal, v_tangent);  // along +t
    v_uv = a_uv;
    v_layer = layer;
    gl_Position = u_view_proj * world;
}
