#version 330 core
// shell.vert: places one vertex of the base surface (pass 0) or of shell layer
// `u_first_layer + gl_InstanceID` (pass 1). A shell is the surface pushed out along
// its normal by length * layer / shells. The layer goes to the fragment shader as a
// flat varying rather than a uniform: all shells are one instanced draw.
//
// Lighting is prepared here as dot products of the light and half vectors with the
// surface frame (normal, tangent, binormal). The fragment shader tilts the normal
// within that frame per pixel, so per-pixel lighting needs only those six numbers:
// dot(frame, L) is linear, so interpolating it is exact for a directional light, and
// it replaces three vec3 normalisations per fragment (the main cost on llvmpipe).

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;   // xyz tangent along +s, w handedness
layout(location = 3) in vec2 a_uv;

uniform mat4 u_model_matrix;
uniform mat4 u_view_proj;
uniform vec3 u_eye_pos;
uniform int u_pass;          // 0: base surface, 1: shells
uniform int u_first_layer;   // layer of instance 0
uniform int u_shells;        // total number of shells N
uniform float u_length;      // fur length
uniform vec3 u_light_dir;    // towards the light, world space

out vec2 v_uv;
out vec3 v_light;   // (N.L, T.L, B.L)
out vec3 v_half;    // (N.H, T.H, B.H)
flat out float v_layer;

void main() {
    float layer = u_pass == 0 ? 0.0 : float(u_first_layer + gl_InstanceID);
    float height = u_length * layer / float(max(u_shells, 1));
    vec3 p = a_position + a_normal * height;

    mat3 rot = mat3(u_model_matrix);  // rotations only: no inverse-transpose needed
    vec4 world = u_model_matrix * vec4(p, 1.0);
    vec3 n = normalize(rot * a_normal);
    vec3 t = normalize(rot * a_tangent.xyz);
    vec3 b = a_tangent.w * cross(n, t);  // along +t

    vec3 l = normalize(u_light_dir);
    vec3 h = normalize(l + normalize(u_eye_pos - world.xyz));
    v_light = vec3(dot(n, l), dot(t, l), dot(b, l));
    v_half = vec3(dot(n, h), dot(t, h), dot(b, h));
    v_uv = a_uv;
    v_layer = layer;
    gl_Position = u_view_proj * world;
}
