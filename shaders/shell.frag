#version 330 core
// shell.frag: the fur function (fur.glsl) decides how much of this shell fragment is
// strand; the strand's normal leans along the function's gradient, and it is lit with
// the seed's layer-attenuated Blinn-Phong or Kajiya-Kay (lighting.glsl). The strands pattern
// (strands.glsl) instead: the layer's strands, their normals leaning away from their
// centres, each tinted by its own colour shift. With maps (maps.glsl), for either
// pattern: the density map thins the coat (the seed's threshold is raised; whole
// strands are dropped), the length map cuts the strands (a fragment above the local
// length is discarded: exact at every pixel, whatever the mesh's vertex spacing, and
// the strands keep the panel's shape below the cut), the colour map tints the
// colours; the base surface (pass 0) takes the colour map only.

#include "fur.glsl"
#include "lighting.glsl"
#include "maps.glsl"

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
    float threshold = v_threshold, subpixel_alpha = v_subpixel_alpha;
    vec3 map_color = vec3(1.0);
    float map_density = 1.0;
#if FURLAB_MAPS
    FurMaps maps = fur_maps(v_uv);
    map_color = maps.color;
    map_density = maps.density;
    if (u_pass != 0) {
        if (v_layer > maps.cut * shells) discard;
        threshold = fur_mapped_threshold(threshold, v_layer, shells, maps.density);
        // The sub-pixel coverage tables are for the panel's density: scaled with it.
        subpixel_alpha *= maps.density;
    }
#endif

#if FURLAB_PATTERN
    // Strands: the layer's height is the fraction along the strand.
    vec2 uv = fur_distorted_uv(v_uv);
    float footprint = FURLAB_ANTIALIAS != 0 ? strand_footprint(uv) : 0.0;
    StrandSample st = strand_sample(uv, v_layer / shells, footprint);
    float alpha = 1.0;
    if (u_pass != 0) {
        // A density map keeps a strand when its own random number is under the map's
        // value: white keeps every strand (r < 1), black none.
        bool kept = float((st.bits * 2654435761u) >> 8u) * (1.0 / 16777216.0) < map_density;
        alpha = kept ? strand_alpha(st, subpixel_alpha) : 0.0;
        if (alpha < 1.0 / 255.0) discard;
    }
    // Screen mode: the derivatives of the continuous margin, as the seed's of value.
    vec2 lean = u_normal_tilt_mode == 1 ? vec2(dFdx(st.margin), dFdy(st.margin)) : st.lean;
    float subpixel = strand_subpixel(footprint);
    vec3 tint = strand_tint(st);
    // The curl's run along the surface per unit of height: cells are pi / cells_t model
    // units wide (params/strand_grid.hpp), the strand rises `length` per unit of h.
    vec2 lateral = st.slope * (kPi / (u_strand_cells.y * max(u_length, 1e-6)));
#else
    FurSample s = fur_sample(v_uv);
    float alpha = 1.0, footprint = 0.0;
    if (u_pass != 0) {
        alpha = fur_alpha(s, threshold, subpixel_alpha, footprint);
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
    vec3 tint = vec3(1.0);
    vec2 lateral = vec2(0.0);
#endif
    vec3 color = tint * fur_shade_strand(v_layer / shells, lean, lateral, v_light, v_half, subpixel, map_color);
    frag_color = vec4(color, alpha);
}
