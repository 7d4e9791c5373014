// shadow.glsl: how much of the key light reaches a point past the model and the fur.
// A point's position in the light's maps (u_shadow_matrix, world to 0..1 and depth;
// the vertex stages compute it, it is affine, so interpolating it is exact) is
// compared with two things the renderer draws from the key light first:
// - shadows on (FURLAB_SHADOWS 1): the model's depth (renderer/renderer_shadow.cpp),
//   one bilinear compare (the sampler's 2x2 percentage-closer filter; four taps cost
//   1.45x the frame on llvmpipe, one 1.2x): an edge a texel soft;
// - self_shadow > 0 (FURLAB_SELF_SHADOW 1): the fur's deep opacity map (Yuksel and
//   Keyser 2008; renderer/renderer_opacity.cpp): the depth where the fur begins seen
//   from the light, and the fur's optical depth summed up to four depths below it.
//   The light left is exp(-self_shadow x the optical depth above the point).
// Not here: which lights are shadowed (lighting.glsl: the key alone).
#ifndef FURLAB_SHADOW_GLSL
#define FURLAB_SHADOW_GLSL

#include "blocks.glsl"  // u_self_shadow, u_opacity_bounds

#if (defined(FURLAB_SHADOWS) && FURLAB_SHADOWS) || (defined(FURLAB_SELF_SHADOW) && FURLAB_SELF_SHADOW)
#define FURLAB_KEY_SHADOWED 1
#else
#define FURLAB_KEY_SHADOWED 0
#endif

#if defined(FURLAB_SHADOWS) && FURLAB_SHADOWS
uniform sampler2DShadow u_shadow_map;

float fur_shadow_at(vec3 coord) {
    // A little towards the light: a root on the lit skin is not behind the skin.
    return texture(u_shadow_map, vec3(coord.xy, coord.z - 0.002));
}
#endif

#if defined(FURLAB_SELF_SHADOW) && FURLAB_SELF_SHADOW
uniform sampler2D u_opacity_front;  // the depth where the fur begins (1: none there)
uniform sampler2D u_opacity_map;    // optical depth of the fur down to u_opacity_bounds

// The fur's optical depth between the light and a point `depth` below the front, read
// from the four sums `tau` at the depths `b`: straight lines between them, from 0 at
// the front, and the deepest sum past the last (the whole coat the light crossed).
float fur_optical_depth(vec4 tau, vec4 b, float depth) {
    if (depth <= b.x) return tau.x * max(depth, 0.0) / b.x;
    if (depth <= b.y) return mix(tau.x, tau.y, (depth - b.x) / (b.y - b.x));
    if (depth <= b.z) return mix(tau.y, tau.z, (depth - b.y) / (b.z - b.y));
    return mix(tau.z, tau.w, min((depth - b.z) / (b.w - b.z), 1.0));
}

// How far (in the map's depth) the light runs down to a point on a strand before it
// meets another strand: a light at angle a to the strands moves across them by sin a
// for a unit of its run, and meets the next strand after the distance between their
// centres, about 1.6 pi^2 / f model units (two strands to each period cell of
// 2 pi^2 / f square put the nearest sqrt(2) pi^2 / f away; the 1.6 is set by the side
// light's measurement, tests/gl/self_shadow_gltest.cpp; the strands pattern has as
// many strands). The layers that near above the point are the strand's own column,
// which lights its side: a light along the strands (a 0) reaches the roots, a grazing
// one meets the next strand soon.
float fur_open_depth(float sin_a) {
    float per_unit = length(vec3(u_shadow_matrix[0][2], u_shadow_matrix[1][2], u_shadow_matrix[2][2]));
    return 15.791367 / u_frequency * per_unit / max(sin_a, 0.05);
}

// The light the fur lets through to `coord`, `open` as fur_open_depth() gives it.
float fur_self_shadow_at(vec3 coord, float open) {
    float front = texture(u_opacity_front, coord.xy).r;
    float depth = coord.z - front - open;
    return exp(-u_self_shadow * fur_optical_depth(texture(u_opacity_map, coord.xy), u_opacity_bounds, depth));
}
#endif

#if FURLAB_KEY_SHADOWED
// The model's shadow at `coord.xyz` times `coord.w`, the fur's light there (the
// vertex stages look it up): 1 lit, 0 in shadow.
float fur_key_light_with(vec4 coord) {
    float light = coord.w;
#if defined(FURLAB_SHADOWS) && FURLAB_SHADOWS
    light *= fur_shadow_at(coord.xyz);
#endif
    return light;
}

// Both, as the look has them, for a point under all the fur (the ground): 1 lit, 0 in shadow.
float fur_key_light_at(vec3 coord) {
    float light = 1.0;
#if defined(FURLAB_SHADOWS) && FURLAB_SHADOWS
    light *= fur_shadow_at(coord);
#endif
#if defined(FURLAB_SELF_SHADOW) && FURLAB_SELF_SHADOW
    light *= fur_self_shadow_at(coord, 0.0);
#endif
    return light;
}
#endif

#endif
