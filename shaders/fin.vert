#version 330 core
// fin.vert: a fin is a quad standing on a silhouette edge of the mesh (found on the
// CPU each frame), from the root (a_height 0) to the fur tip (1), bent by the same
// wind as the shells so the two stay together.

#include "wind.glsl"
#include "layers.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;
layout(location = 3) in vec2 a_uv;
layout(location = 4) in float a_height;

uniform mat4 u_model_matrix;
uniform mat4 u_view_proj;
uniform vec3 u_eye_pos;
uniform vec3 u_light_dir;

out vec2 v_uv;
out float v_height;
out vec3 v_light;
out vec3 v_half;
out float v_facing;   // |N.V|: 0 when the edge is exactly on the silhouette
out float v_threshold;
out float v_subpixel_alpha;

void main() {
    mat3 rot = mat3(u_model_matrix);
    vec3 root = (u_model_matrix * vec4(a_position, 1.0)).xyz;
    vec3 n = normalize(rot * a_normal);
    vec3 t = normalize(rot * a_tangent.xyz);
    vec3 bend_dir, dir;
    float angle;
    fur_bend(root, n, t, bend_dir, angle);
    vec3 world = root + fur_arc(n, bend_dir, angle, a_height, u_length, dir);
    t = normalize(t - dir * dot(t, dir));
    vec3 b = a_tangent.w * cross(dir, t);

    vec3 l = normalize(u_light_dir);
    vec3 v = normalize(u_eye_pos - world);
    vec3 hv = normalize(l + v);
    v_light = vec3(dot(dir, l), dot(t, l), dot(b, l));
    v_half = vec3(dot(dir, hv), dot(t, hv), dot(b, hv));
    v_facing = abs(dot(n, normalize(u_eye_pos - root)));
    // The fin at height h shows the layer at that height; a fin faces the viewer, so
    // its pattern is never seen obliquely (facing 1).
    float shells = float(max(u_shells, 1));
    float layer = 1.0 + a_height * (shells - 1.0);
    v_threshold = fur_threshold(layer, shells);
    v_subpixel_alpha = fur_subpixel_alpha(layer, shells, 1.0);
    v_uv = a_uv;
    v_height = a_height;
    gl_Position = u_view_proj * vec4(world, 1.0);
}
