// coat.glsl: one layer of the coat at one point: how much of it is strand (the seed's
// function or the strands pattern, with the maps), and that strand's lit colour. The
// shells evaluate it once per fragment (shell.frag); the marched pass evaluates it at
// each layer its view ray crosses (march.frag), so an edit to the fur function or the
// lighting changes both methods. Not here: where the layer's point is (the vertex
// stage for the shells, the ray for the march) or how layers are composited.
//
// Screen derivatives: a shell fragment takes them of its own values (dFdx), as the
// report does. The march cannot (its layers are steps of a loop, and derivatives in a
// loop with a per-pixel exit are undefined), so march.frag defines FURLAB_MARCH_PASS 1
// and passes the texture coordinates' derivatives for the layer, from which each
// derivative here is the analytic chain rule of the same function.
#ifndef FURLAB_COAT_GLSL
#define FURLAB_COAT_GLSL

#ifndef FURLAB_MARCH_PASS
#define FURLAB_MARCH_PASS 0
#endif

#include "fur.glsl"
#include "lighting.glsl"
#include "maps.glsl"
#include "markings.glsl"

// Colour and alpha of layer `layer` (0 the skin, 1..shells) at texture point `uv` (the
// strand's root). `threshold` and `subpixel_alpha` as fur_threshold() and
// fur_subpixel_alpha() give them; `frame_light`/`frame_half` as fur_displace(). For a
// shell layer (`is_shell`) alpha below 1/255 gives 0 and no lighting is spent on it:
// the caller drops the fragment. The skin is opaque. `duv_dx`/`duv_dy`: the
// derivatives of `uv` across the pixel, read only with FURLAB_MARCH_PASS.
// coat_layer_sampled: the same with the seed's fur_sample(uv) already taken (`s`,
// read only by the seed's pattern): the march takes it once for its bare-layer test
// and the coat.
vec4 coat_layer_sampled(vec2 uv, FurSample s, float layer, float threshold, float subpixel_alpha, vec3 frame_light,
                        vec3 frame_half, bool is_shell, vec2 duv_dx, vec2 duv_dy) {
    float shells = float(max(u_shells, 1));
    vec3 map_color = coat_markings(uv);
    float map_density = 1.0;
    // Whether the fragment holds strand (`live`), and the lighting in a block that only
    // such fragments enter rather than after an early return: llvmpipe ran whatever
    // followed a return for every pixel of its group, masked (this form measured 3.5%
    // faster on the default shells, docs/speed.md). The screen derivatives are taken
    // before the block, in uniform control flow.
    bool live = true;
#if FURLAB_MAPS
    FurMaps maps = fur_maps(uv);
    map_color *= maps.color;
    map_density = maps.density;
    if (is_shell) {
        live = layer <= maps.cut * shells;
        threshold = fur_mapped_threshold(threshold, layer, shells, maps.density);
        // The sub-pixel coverage tables are for the panel's density: scaled with it.
        subpixel_alpha *= maps.density;
    }
#endif
    vec4 result = vec4(0.0);

#if FURLAB_PATTERN
    // Strands: the layer's height is the fraction along the strand.
    vec2 st_uv = fur_distorted_uv(uv);
#if FURLAB_MARCH_PASS
    vec2 cell_dx = duv_dx * u_strand_cells, cell_dy = duv_dy * u_strand_cells;
    float footprint = FURLAB_ANTIALIAS != 0 ? max(length(vec2(cell_dx.x, cell_dy.x)), length(vec2(cell_dx.y, cell_dy.y)))
                                            : 0.0;
#else
    float footprint = FURLAB_ANTIALIAS != 0 ? strand_footprint(st_uv) : 0.0;
#endif
    StrandSample st = strand_sample(st_uv, layer / shells, footprint);
    float alpha = 1.0;
    if (is_shell) {
        alpha = strand_kept(st, map_density) ? strand_alpha(st, subpixel_alpha) : 0.0;
        live = live && alpha >= 1.0 / 255.0;
    }
    // Screen mode: the derivatives of the continuous margin, as the seed's of value.
#if FURLAB_MARCH_PASS
    // d margin = dot(unit vector to the centre, d p): the chain rule of radius - |centre - p|.
    vec2 to_centre = st.lean / max(length(st.lean), 1e-6);
    vec2 screen_lean = vec2(dot(to_centre, cell_dx), dot(to_centre, cell_dy));
#else
    vec2 screen_lean = vec2(dFdx(st.margin), dFdy(st.margin));
#endif
    if (live) {
        vec2 lean = u_normal_tilt_mode == 1 ? screen_lean : st.lean;
        float subpixel = strand_subpixel(footprint);
        vec3 tint = strand_tint(st);
        // The curl's run along the surface per unit of height: cells are pi / cells_t model
        // units wide (params/strand_grid.hpp), the strand rises `length` per unit of h.
        vec2 lateral = st.slope * (kPi / (u_strand_cells.y * max(u_length, 1e-6)));
        result = vec4(tint * fur_shade_strand(layer / shells, lean, lateral, frame_light, frame_half, subpixel,
                                              map_color), alpha);
    }
#else
    float alpha = 1.0, footprint = 0.0;
#if FURLAB_MARCH_PASS
    // The phase is (2 f_s s', f t'): its derivatives, the noise's own slope left out.
    vec2 scale = vec2(2.0 * u_frequency_s, u_frequency);
    vec2 phase_dx = duv_dx * scale, phase_dy = duv_dy * scale;
#endif
    if (is_shell) {
#if FURLAB_MARCH_PASS
        alpha = fur_alpha_with(s, threshold, subpixel_alpha, phase_dx, phase_dy, footprint);
#else
        alpha = fur_alpha(s, threshold, subpixel_alpha, footprint);
#endif
        // Transparent fragments cost blending for nothing (the caller drops them).
        live = live && alpha >= 1.0 / 255.0;
    }
#if !FURLAB_MARCH_PASS
    // The seed's screen mode: the screen derivatives of the continuous function (not
    // of alpha, whose steps would make every strand's rim glow).
    vec2 screen_lean = vec2(dFdx(abs(s.sum)), dFdy(abs(s.sum)));
#endif
    if (live) {
        vec2 lean;
        if (u_normal_tilt_mode == 1) {
#if FURLAB_MARCH_PASS
            float sign_g = s.sum >= 0.0 ? 1.0 : -1.0;
            vec2 slope = sign_g * cos(s.phase);
            lean = vec2(dot(slope, phase_dx), dot(slope, phase_dy));
#else
            lean = screen_lean;
#endif
        } else {
            lean = fur_lean(s);
        }
        result = vec4(fur_shade_strand(layer / shells, lean, vec2(0.0), frame_light, frame_half, fur_subpixel(footprint),
                                       map_color), alpha);
    }
#endif
    return result;
}

// The sample coat_layer_sampled() reads: the seed's at `uv`; nothing for the strands.
FurSample coat_sample(vec2 uv) {
#if FURLAB_PATTERN
    return FurSample(0.0, vec2(0.0));  // not read
#else
    return fur_sample(uv);
#endif
}

vec4 coat_layer(vec2 uv, float layer, float threshold, float subpixel_alpha, vec3 frame_light, vec3 frame_half,
                bool is_shell, vec2 duv_dx, vec2 duv_dy) {
    return coat_layer_sampled(uv, coat_sample(uv), layer, threshold, subpixel_alpha, frame_light, frame_half, is_shell,
                              duv_dx, duv_dy);
}

#endif
