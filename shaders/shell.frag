#version 330 core
// shell.frag: the fur function (fur.glsl) decides how much of this shell fragment is
// strand; the strand's normal leans along the function's gradient, and it is lit with
// the seed's layer-attenuated Blinn-Phong (lighting.glsl). The strands pattern
// (strands.glsl) instead: the layer's strands, their normals leaning away from their
// centres, each tinted by its own colour shift.

#include "fur.glsl"
#include "lighting.glsl"

in vec2 v_uv;
in vec3 v_light;
in vec3 v_half;
flat in float v_layer;
flat in float v_threshold;
in float v_subpixel_alpha;

uniform int u_pass;

out vec4 frag_color;

void main() {
    float shells = float(max(u_shells, 1));
#if FURLAB_PATTERN
    // Strands: the layer's height is the fraction along the strand.
    vec2 uv = fur_distorted_uv(v_uv);
    float footprint = FURLAB_ANTIALIAS != 0 ? strand_footprint(uv) : 0.0;
    StrandSample st = strand_sample(uv, v_layer / shells);
    st.footprint = footprint;
    float alpha = 1.0;
    if (u_pass != 0) {
        alpha = strand_alpha(st, v_subpixel_alpha);
        if (alpha < 1.0 / 255.0) discard;
    }
    // Screen mode: the derivatives of the continuous margin, as the seed's of value.
    vec2 lean = u_normal_tilt_mode == 1 ? vec2(dFdx(st.margin), dFdy(st.margin)) : st.lean;
    vec3 color = strand_tint(st) * fur_shade(v_layer / shells, lean, v_light, v_half, strand_subpixel(footprint));
#else
    FurSample s = fur_sample(v_uv);

    float alpha = 1.0, footprint = 0.0;
    if (u_pass != 0) {
        alpha = fur_alpha(s, v_threshold, v_subpixel_alpha, footprint);
        // Transparent fragments cost blending for nothing.
        if (alpha < 1.0 / 255.0) discard;
    }

    vec2 lean;
    if (u_normal_tilt_mode == 1) {
        // The seed: screen-space derivatives of the continuous function (not of alpha,
        // whose steps would make every strand's rim glow).
        lean = vec2(dFdx(abs(s.sum)), dFdy(abs(s.sum)));
    } else {
        lean = fur_lean(s);
    }
    float subpixel = fur_subpixel(footprint);
    vec3 color = fur_shade(v_layer / shells, lean, v_light, v_half, subpixel);
#endif
    frag_color = vec4(color, alpha);
}
