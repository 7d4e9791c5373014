#version 330 core
// shell.vert: one vertex of the base surface (pass 0) or of shell layer
// `u_first_layer + gl_InstanceID` (pass 1). A shell vertex sits at height
// layer/shells along its strand, which the wind and gravity bend (wind.glsl). The
// layer goes to the fragment shader as a flat varying: all shells are one instanced
// draw. Lighting is prepared as frame dot products (lighting.glsl), both
// shared with the fins (displace.glsl).

#include "displace.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;   // xyz tangent along +s, w handedness
layout(location = 3) in vec2 a_uv;
layout(location = 7) in vec3 a_skin_lag;  // a moving skin's drag here, model space (renderer_skin.cpp)

uniform int u_pass;          // 0: base surface, 1: shells
uniform int u_first_layer;   // layer of instance 0

out vec2 v_uv;
out vec3 v_light;   // (N.L, T.L, B.L)
out vec3 v_half;    // (N.H, T.H, B.H)
#if FURLAB_KEY_SHADOWED
out vec4 v_shadow_coord;  // shadow.glsl's coordinate, w the fur's light there
#endif
#if FURLAB_ENV
out vec3 v_env_diffuse;   // environment.glsl's, evaluated at the vertex
out vec3 v_env_radiance;
#endif
#if FURLAB_RIG
out vec3 v_rig_light[2];  // the fill's and the rim's, as v_light and v_half
out vec3 v_rig_half[2];
#endif
flat out float v_layer;
flat out float v_threshold;     // of this layer, see fur_threshold()
out float v_subpixel_alpha;     // see fur_subpixel_alpha()

#if defined(FURLAB_OPACITY_PASS) && FURLAB_OPACITY_PASS
uniform int u_layer_stride;  // the opacity pass draws every this many layers
#else
const int u_layer_stride = 1;
#endif

void main() {
    float layer = u_pass == 0 ? 0.0 : float(u_first_layer + gl_InstanceID * u_layer_stride);
    float h = layer / float(max(u_shells, 1));

    fur_skin_drag = mat3(u_model_matrix) * a_skin_lag;
    FurPoint f = fur_displace(a_position, a_normal, a_tangent, a_uv, h);
    v_light = f.light;
    v_half = f.halfway;
#if FURLAB_KEY_SHADOWED
    v_shadow_coord = f.shadow_coord;
#endif
#if FURLAB_ENV
    v_env_diffuse = f.env_diffuse;
    v_env_radiance = f.env_radiance;
#endif
#if FURLAB_RIG
    v_rig_light = f.rig_light;
    v_rig_half = f.rig_half;
#endif
    v_threshold = fur_threshold(layer, float(max(u_shells, 1)));
    float facing = dot(f.dir, normalize(u_eye_pos - f.world));
#if defined(FURLAB_OPACITY_PASS) && FURLAB_OPACITY_PASS
    v_subpixel_alpha = fur_light_alpha(layer, facing);  // `facing` the light
#else
    v_subpixel_alpha = fur_subpixel_alpha(layer, float(max(u_shells, 1)), facing);
#endif
    v_uv = a_uv;
    v_layer = layer;
    gl_Position = u_view_proj * vec4(f.world, 1.0);
}
