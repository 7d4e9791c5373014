#version 330 core
// fin.vert: a fin is a quad standing on a silhouette edge of the mesh (found on the
// CPU each frame), from the root (a_height 0) to the fur tip (1), bent by the same
// wind as the shells (displace.glsl) so the two stay together.

#include "displace.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;
layout(location = 3) in vec2 a_uv;
layout(location = 4) in float a_height;
layout(location = 7) in vec3 a_skin_lag;  // a moving skin's drag here, model space (renderer_skin.cpp)


out vec2 v_uv;
out float v_height;
out vec3 v_light;
out vec3 v_half;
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
out float v_facing;   // |N.V|: 0 when the edge is exactly on the silhouette
out float v_threshold;
out float v_subpixel_alpha;

void main() {
    fur_skin_drag = mat3(u_model_matrix) * a_skin_lag;
    FurPoint f = fur_displace(a_position, a_normal, a_tangent, a_uv, a_height);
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
    v_facing = abs(dot(f.normal, normalize(u_eye_pos - f.root)));
    // The fin at height h shows the layer at that height; a fin faces the viewer, so
    // its pattern is never seen obliquely (facing 1).
    float shells = float(max(u_shells, 1));
    float layer = 1.0 + a_height * (shells - 1.0);
    v_threshold = fur_threshold(layer, shells);
    v_subpixel_alpha = fur_subpixel_alpha(layer, shells, 1.0);
    v_uv = a_uv;
    v_height = a_height;
    gl_Position = u_view_proj * vec4(f.world, 1.0);
}
