#version 330 core
// shell.frag: one fragment of the base surface (pass 0, opaque) or of a shell layer:
// the coat's layer at the fragment's texture point (coat.glsl: the fur function or
// the strands pattern, the maps, the seed's layer-attenuated Blinn-Phong or
// Kajiya-Kay). A shell fragment with nothing of a strand is dropped.

#include "coat.glsl"

in vec2 v_uv;
in vec3 v_light;
in vec3 v_half;
#if FURLAB_SHADOWS
in vec3 v_shadow_coord;
#endif
#if FURLAB_ENV
in vec3 v_env_diffuse;
in vec3 v_env_radiance;
#endif
#if FURLAB_RIG
in vec3 v_rig_light[2];
in vec3 v_rig_half[2];
#endif
flat in float v_layer;
flat in float v_threshold;
in float v_subpixel_alpha;

uniform int u_pass;

out vec4 frag_color;

void main() {
#if FURLAB_SHADOWS
    fur_key_shadow = fur_shadow_at(v_shadow_coord);
#endif
#if FURLAB_ENV
    fur_env_diffuse = v_env_diffuse;
    fur_env_radiance = v_env_radiance;
#endif
#if FURLAB_RIG
    fur_rig_light = v_rig_light;
    fur_rig_half = v_rig_half;
#endif
    vec4 coat = coat_layer(v_uv, v_layer, v_threshold, v_subpixel_alpha, v_light, v_half, u_pass != 0, vec2(0.0),
                           vec2(0.0));
    if (u_pass != 0 && coat.a < 1.0 / 255.0) discard;
    vec3 color = coat.rgb;
    float alpha = coat.a;
    frag_color = vec4(color, alpha);
}
