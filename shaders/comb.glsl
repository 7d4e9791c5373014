// comb.glsl: the comb (the scene's comb_direction, comb_strength and comb_map, and the
// coat's comb_follow) as a lean along the skin: a vector in the tangent plane whose
// direction is where the strand leans and whose length is the lean's angle at the
// root. The vertex stages read it (fur_displace for the shells and the fins, the
// march's hull), so both methods, the fins and both patterns lean alike; wind.glsl
// makes one arc of it and the wind's bend. Not here: the arc itself (wind.glsl).
#ifndef FURLAB_COMB_GLSL
#define FURLAB_COMB_GLSL

#include "blocks.glsl"

#if FURLAB_MAPS
uniform sampler2D u_comb_map;  // a flow map; a look without one binds a texel of 128
#endif

// The lean at full strength: 80 degrees, close to the skin while the layers still
// stand apart (at 90 every shell would lie on the surface).
const float kCombMaxTilt = 1.3962634;

// n: the unit normal, t: the tangent along +s (orthogonal to n), handedness: its w;
// world space. uv: the root's texture point, where the flow map is read.
vec3 fur_comb(vec3 n, vec3 t, float handedness, vec2 uv) {
    vec3 c = mat3(u_model_matrix) * u_comb_direction;
    c -= n * dot(c, n);
    float m = length(c);
    vec3 v = m > 1e-6 ? c / m : vec3(0.0);
#if FURLAB_MAPS
    // In whole steps of the 8-bit texel, so that 128 is none exactly (0.5 has no
    // 8-bit value) and a neutral map leans nothing: 255 is +1, 0 a hair past -1.
    vec2 flow = clamp((floor(textureLod(u_comb_map, uv, 0.0).rg * 255.0 + 0.5) - 128.0) / 127.0, -1.0, 1.0);
    v += flow.x * t + flow.y * (handedness * cross(n, t));
#endif
    float len = length(v);
    float s = clamp(u_comb_strength * u_comb_follow, 0.0, 1.0) * min(len, 1.0);
    return len > 1e-6 ? v * (s * kCombMaxTilt / len) : vec3(0.0);
}

#endif
