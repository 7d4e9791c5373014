#version 330 core
// march.vert: one vertex of the outermost shell for the marched method (march.frag):
// the root pushed out by the full fur length along its normal, unbent, so the hull
// encloses every strand (bending only lowers a tip). What the fragment stage needs to
// walk the ray down to the root goes with it: the root's frame and texture point, and
// the comb's lean and the wind's bend at the root (comb.glsl, wind.glsl), which vary
// slowly over the surface and are interpolated as the bend's direction times the
// tip's angle from the normal, and the root's lean.

#include "displace.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;   // xyz tangent along +s, w handedness
layout(location = 3) in vec2 a_uv;
layout(location = 7) in vec3 a_skin_lag;  // a moving skin's drag here, model space (renderer_skin.cpp)


out vec3 v_hull;     // the hull point, world space
out vec3 v_normal;   // the root's normal, world space
out vec4 v_tangent;  // the root's tangent, world space, and the handedness
out vec3 v_bend;     // bend direction times the tip's angle from the normal (tilt + turn)
out float v_tilt;    // the root's lean from the normal (the comb's)
out vec2 v_uv;

void main() {
    mat3 rot = mat3(u_model_matrix);  // rotations only, as in displace.glsl
    fur_skin_drag = rot * a_skin_lag;
    vec3 root = (u_model_matrix * vec4(a_position, 1.0)).xyz;
    v_normal = normalize(rot * a_normal);
    v_tangent = vec4(normalize(rot * a_tangent.xyz), a_tangent.w);
    vec3 bend_dir;
    float tilt, angle;
    vec3 t = normalize(v_tangent.xyz - v_normal * dot(v_normal, v_tangent.xyz));
    fur_bend(root, v_normal, v_tangent.xyz, fur_comb(v_normal, t, a_tangent.w, a_uv), bend_dir, tilt, angle);
    v_bend = bend_dir * (tilt + angle);
    v_tilt = tilt;
    v_uv = a_uv;
    v_hull = root + v_normal * u_length;
    gl_Position = u_view_proj * vec4(v_hull, 1.0);
}
