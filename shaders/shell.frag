#version 330 core
// shell.frag: one fragment of the base surface (pass 0, opaque) or of a shell layer:
// the coat's layer at the fragment's texture point (coat.glsl: the fur function or
// the strands pattern, the maps, the seed's layer-attenuated Blinn-Phong or
// Kajiya-Kay). A shell fragment with nothing of a strand is dropped.
// Built a second time with FURLAB_OPACITY_PASS 1, as the opacity program
// (renderer/renderer_opacity.cpp): seen from the key light, pass 2 is the outermost
// shell drawn whole (the depth where the fur begins), pass 1 a shell's coverage as
// optical depth, added into the four sums of shadow.glsl's opacity map that lie below it.
// That coverage is the layer's mean for many strands to a texel, as far as the light
// crosses the strands (layers.glsl's fur_light_alpha): a light along them runs
// between them and lights their sides, a light across them meets them side-on.
// The strands' own shapes would shadow each strand with its own upper part, which a
// cone lit from its tip is not.

#include "coat.glsl"

in vec2 v_uv;
in vec3 v_light;
in vec3 v_half;
#if FURLAB_KEY_SHADOWED
in vec4 v_shadow_coord;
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

#if defined(FURLAB_OPACITY_PASS) && FURLAB_OPACITY_PASS
uniform int u_layer_stride;  // every this many layers drawn: each stands for as many

void main() {
    if (u_pass == 2) {  // the front: depth only
        frag_color = vec4(0.0);
        return;
    }
    float alpha = v_subpixel_alpha;
#if FURLAB_MAPS
    // As the shells (coat.glsl): none above the local length, sparser where it is.
    FurMaps maps = fur_maps(v_uv);
    if (v_layer > maps.cut * float(max(u_shells, 1))) discard;
    alpha *= maps.density;
#endif
    if (alpha < 1.0 / 255.0) discard;
    // Transmittances multiply: their logarithms add, and blending adds.
    float tau = -log(1.0 - min(alpha, 0.995)) * float(u_layer_stride);
    float depth = gl_FragCoord.z - texelFetch(u_opacity_front, ivec2(gl_FragCoord.xy), 0).r;
    frag_color = tau * vec4(lessThan(vec4(depth), u_opacity_bounds));
}
#else
void main() {
#if FURLAB_KEY_SHADOWED
    fur_key_shadow = fur_key_light_with(v_shadow_coord);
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
#endif
