// shadow.glsl: the key light's shadow (shadows on, FURLAB_SHADOWS 1): a point's
// position in the shadow map (u_shadow_matrix, world to the map's 0..1 and depth;
// the vertex stages compute it, it is affine, so interpolating it is exact) compared
// with the model's depth there (renderer/renderer_shadow.cpp). One bilinear compare
// (the sampler's 2x2 percentage-closer filter; four taps cost 1.45x the frame on
// llvmpipe, one 1.2x): an edge a texel soft. 1: lit, 0: in shadow.
#ifndef FURLAB_SHADOW_GLSL
#define FURLAB_SHADOW_GLSL

#if defined(FURLAB_SHADOWS) && FURLAB_SHADOWS
uniform sampler2DShadow u_shadow_map;

float fur_shadow_at(vec3 coord) {
    // A little towards the light: a root on the lit skin is not behind the skin.
    return texture(u_shadow_map, vec3(coord.xy, coord.z - 0.002));
}
#endif

#endif
