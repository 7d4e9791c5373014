// kajiya_kay.glsl: the `kajiya_kay` lighting model (included by lighting.glsl when
// FURLAB_LIGHTING is 1; blinn_phong compiles none of it, so its renders stay as they
// were). A strand is lit as a thin cylinder along its tangent T (Kajiya and Kay
// 1989): diffuse from sin(T, L), highlights from sin(T, H). The two highlights are
// Scheuermann's practical form (ShaderX3, GDC 2004): each lobe's tangent is shifted,
// T' = normalize(T + shift N), so the white primary (reflected at the cuticle) and
// the secondary tinted by the coat's colour (light that went through the strand)
// sit at different places along the strand; smoothstep(-1, 0, T'.H) fades each lobe
// out as the tangent points away from the half vector.
// T is the shell's frame's N axis, which displace.glsl turned with the wind, gravity
// and the lag, leaned by the normal tilt's lean (per strand, per pixel) and by the
// curl's run along the surface (the strands pattern: strands.glsl's slope).
// Not here: the frame (displace.glsl), Blinn-Phong and the colours (lighting.glsl).
#ifndef FURLAB_KAJIYA_KAY_GLSL
#define FURLAB_KAJIYA_KAY_GLSL

#include "blocks.glsl"  // u_primary_shift ... u_secondary_strength

// One highlight lobe from c = T.H. A standing strand has no card whose normal could
// be N, so N is the unit vector normal to T in the plane of T and H: the shift then
// turns the highlight's cone by exactly atan(shift), T'.H = (c + shift sin) /
// sqrt(1 + shift^2), for any T and H, and no vector is normalised.
float kajiya_kay_lobe(float c, float shift, float gloss) {
    float s = sqrt(max(1.0 - c * c, 0.0));
    float shifted = (c + shift * s) * inversesqrt(1.0 + shift * shift);
    float dir_atten = smoothstep(-1.0, 0.0, shifted);
    return dir_atten * pow(sqrt(max(1.0 - shifted * shifted, 0.0)), gloss);
}

// The gloss of a lobe whose tangents are averaged over a pixel (`spread`, the mean
// length of the tilted directions): lower, as Blinn-Phong's shininess in lighting.glsl.
float kajiya_kay_filtered_gloss(float gloss, float spread) {
    return spread * gloss / (spread + gloss * (1.0 - spread));
}

// As fur_shade_blinn_phong (lighting.glsl), with the strand's `lateral` run along
// the surface per unit of its height in (T, B) (0 for the seed pattern).
vec3 fur_shade_kajiya_kay(float h, vec2 lean, vec2 lateral, vec3 frame_light, vec3 frame_half, float subpixel,
                          vec3 map_color) {
    lean *= 1.0 - subpixel;
    float spread = mix(1.0, u_tilt_spread, subpixel);
    // The tangent in the frame (N, T, B): along the bent strand, run sideways by the
    // curl, leaned as lighting.glsl leans the normal.
    vec3 tangent = vec3(1.0, lateral - u_normal_tilt * lean);
    tangent *= inversesqrt(dot(tangent, tangent));
    float t_dot_l = dot(tangent, frame_light);
    float t_dot_h = dot(tangent, frame_half);
    // The body shades the coat's far side: strands there have light only across them.
    float lit = smoothstep(-0.2, 0.4, frame_light.x);
    // Wrapped: a strand lit along its axis (the coat facing the light) gets half.
    float sin_tl = sqrt(max(1.0 - t_dot_l * t_dot_l, 0.0));
    float diffuse = spread * lit * (0.5 + 0.5 * sin_tl);

    float g1 = kajiya_kay_filtered_gloss(u_primary_gloss, spread);
    float g2 = kajiya_kay_filtered_gloss(u_secondary_gloss, spread);
    float primary = (1.0 + g1) / (1.0 + u_primary_gloss) * kajiya_kay_lobe(t_dot_h, u_primary_shift, g1);
    float secondary = (1.0 + g2) / (1.0 + u_secondary_gloss) * kajiya_kay_lobe(t_dot_h, u_secondary_shift, g2);
    vec3 coat = u_tint * mix(u_root_color, u_tip_color, h) * map_color;
    vec3 specular = lit * mix(1.0, u_tip_gloss, h) *
                    (u_primary_strength * primary * vec3(1.0) + u_secondary_strength * secondary * coat);
    return fur_attenuation(h) * (fur_matte_mapped(h, diffuse, map_color) + specular);
}

#endif
