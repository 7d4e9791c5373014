#version 330 core
// shell.vert: one vertex of the base surface (pass 0) or of shell layer
// `u_first_layer + gl_InstanceID` (pass 1). A shell vertex sits at height
// layer/shells along its strand, which the wind and gravity bend (wind.glsl). The
// layer goes to the fragment shader as a flat varying: all shells are one instanced
// draw. Lighting is prepared as frame dot products (lighting.glsl).

#include "wind.glsl"
#include "layers.glsl"


layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;   // xyz tangent along +s, w handedness
layout(location = 3) in vec2 a_uv;

uniform mat4 u_model_matrix;
uniform mat4 u_view_proj;
uniform vec3 u_eye_pos;
uniform int u_pass;          // 0: base surface, 1: shells
uniform int u_first_layer;   // layer of instance 0
uniform vec3 u_light_dir;    // towards the light, world space

out vec2 v_uv;
out vec3 v_light;   // (N.L, T.L, B.L)
out vec3 v_half;    // (N.H, T.H, B.H)
flat out float v_layer;
flat out float v_threshold;     // of this layer, see fur_threshold()
out float v_subpixel_alpha;     // see fur_subpixel_alpha()

void main() {
    float layer = u_pass == 0 ? 0.0 : float(u_first_layer + gl_InstanceID);
    float h = layer / float(max(u_shells, 1));

    mat3 rot = mat3(u_model_matrix);  // rotations only: no inverse-transpose needed
    vec3 root = (u_model_matrix * vec4(a_position, 1.0)).xyz;
    vec3 n = normalize(rot * a_normal);
    vec3 t = normalize(rot * a_tangent.xyz);

    vec3 bend_dir, dir;
    float angle;
    fur_bend(root, n, t, bend_dir, angle);
    vec3 world = root + fur_arc(n, bend_dir, angle, h, u_length, dir);
    // Shade with the frame turned with the strand.
    t = normalize(t - dir * dot(t, dir));
    vec3 b = a_tangent.w * cross(dir, t);  // along +t

    vec3 l = normalize(u_light_dir);
    vec3 hv = normalize(l + normalize(u_eye_pos - world));
    v_light = vec3(dot(dir, l), dot(t, l), dot(b, l));
    v_half = vec3(dot(dir, hv), dot(t, hv), dot(b, hv));
    v_threshold = fur_threshold(layer, float(max(u_shells, 1)));
    float facing = dot(dir, normalize(u_eye_pos - world));
    v_subpixel_alpha = fur_subpixel_alpha(layer, float(max(u_shells, 1)), facing);
    v_uv = a_uv;
    v_layer = layer;
    gl_Position = u_view_proj * vec4(world, 1.0);
}
