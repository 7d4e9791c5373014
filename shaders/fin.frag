#version 330 core
// fin.frag: a fin shows the fur in profile. At height h above the edge the strand
// is present where the shell at that height would be opaque, so the fin evaluates the
// same fur function (or strands.glsl's strands at height h) along the edge with the
// layer of height h: strands seen side-on,
// thinning towards the tips exactly as the shells do, so fins and shells blend.

#include "fur.glsl"
#include "lighting.glsl"
#include "maps.glsl"
#include "markings.glsl"

in vec2 v_uv;
in float v_height;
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
in float v_facing;
in float v_threshold;
in float v_subpixel_alpha;


out vec4 frag_color;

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
    float threshold = v_threshold, subpixel_alpha = v_subpixel_alpha;
    vec3 map_color = coat_markings(v_uv);
    float map_density = 1.0;
#if FURLAB_MAPS
    // As the shells (coat.glsl): cut above the local length, sparser, tinted.
    FurMaps maps = fur_maps(v_uv);
    if (v_height > maps.cut) discard;
    float shells = float(max(u_shells, 1));
    threshold = fur_mapped_threshold(threshold, 1.0 + v_height * (shells - 1.0), shells, maps.density);
    subpixel_alpha *= maps.density;
    map_color *= maps.color;
    map_density = maps.density;
#endif
#if FURLAB_PATTERN
    vec2 uv = fur_distorted_uv(v_uv);
    StrandSample st = strand_sample(uv, v_height, FURLAB_ANTIALIAS != 0 ? strand_footprint(uv) : 0.0);
#else
    FurSample s = fur_sample(v_uv);
#endif
    // Fins fade out where the edge turns towards the viewer: there the shells show
    // the fur well and a fin would be seen at a slant.
    float fade = 1.0 - smoothstep(0.15, 0.5, v_facing);
    // Near the root the shells already cover the contour, seen edge-on there and so
    // showing their bright upper layers; the fin's shadowed root drawn over them made a
    // dark broken line along the base's silhouette (still faint with a fade over the
    // lowest third). Fins show from 10% of the height and fully from 40%.
    float footprint;
    float root_fade = smoothstep(0.1, 0.4, v_height);
#if FURLAB_PATTERN
    // The density map keeps the same strands as on the shells.
    float alpha = strand_kept(st, map_density) ? u_fin_opacity * fade * root_fade * strand_alpha(st, subpixel_alpha) : 0.0;
    vec3 tint = strand_tint(st);
    // As the shells' (coat.glsl): the curl's run along the surface, for Kajiya-Kay.
    vec2 lateral = st.slope * (kPi / (u_strand_cells.y * max(u_length, 1e-6)));
#else
    float alpha = u_fin_opacity * fade * root_fade * fur_alpha(s, threshold, subpixel_alpha, footprint);
    vec3 tint = vec3(1.0);
    vec2 lateral = vec2(0.0);
#endif
    if (alpha < 1.0 / 255.0) discard;
    // Shaded as if half-way up at the root: the inner shadow darkens roots buried
    // under the coat, but a fin shows strands in profile where the coat ends, lit from
    // the side; with the full shadow the fins drew a dark band along the contour.
    vec3 color = tint * fur_shade_strand(0.5 + 0.5 * v_height, vec2(0.0), lateral, v_light, v_half, 0.0, map_color);
    frag_color = vec4(color, alpha);
}
