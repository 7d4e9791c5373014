// lighting.glsl: the seed's per-pixel ambient + diffuse + Blinn-Phong specular,
// attenuated towards the inner shells, or (FURLAB_LIGHTING 1, `lighting` =
// kajiya_kay) Kajiya-Kay along the strand's tangent with Scheuermann's two shifted
// highlights (kajiya_kay.glsl). The vertex stage passes the light and half
// vectors as dot products with the surface frame (normal, tangent, binormal); the
// fragment stage tilts the normal within that frame per pixel, so it needs no vector
// normalisation (dot(frame, L) is linear, so interpolating it is exact for a
// directional light). The background polygon shades with its matte part.
// With FURLAB_RIG 1 (a fill or rim light on, or a key that is not white at 1) the
// model runs once a light: the key's from the stage's frame vectors, the fill's and
// the rim's from fur_rig_light/fur_rig_half, which the stage sets before shading.
// The ambient is counted once, and each light adds its colour times its direct part.
// With FURLAB_SHADOWS or FURLAB_SELF_SHADOW 1 the key's direct part is scaled by the
// light that reaches the point past the model and the fur (shadow.glsl).
#ifndef FURLAB_LIGHTING_GLSL
#define FURLAB_LIGHTING_GLSL

#include "blocks.glsl"  // the colours and the lighting settings
#include "environment.glsl"
#include "shadow.glsl"

#if FURLAB_KEY_SHADOWED
// How much of the key light reaches this fragment past the model and the fur (the
// stage sets it).
float fur_key_shadow = 1.0;
#endif

#if defined(FURLAB_ENV) && FURLAB_ENV
// The environment at this fragment (the stage sets them): its diffuse light, in place
// of the constant ambient's 1, and the light its highlight mirrors.
vec3 fur_env_diffuse = vec3(1.0);
vec3 fur_env_radiance = vec3(0.0);
#endif
// Declared by the shader, not by the field table: the panel shows them from these
// annotations and presets keep them under "shader_params" (params/shader_params.hpp).
uniform vec3 u_tint;        // @color default=1,1,1 label="Tint"
uniform float u_tip_gloss;  // @param min=0 max=3 default=1 label="Tip gloss"

// The coat's colour at height `h` (0 root, 1 tip) under ambient light plus
// `diffuse` (the normal's cosine to the light, filtered): no highlight, and before
// the inner shadow. Also what the background polygon shades with.
// `map_color` (a colour map's texel, maps.glsl) multiplies the root and tip colours.
vec3 fur_matte_mapped(float h, float diffuse, vec3 map_color) {
    vec3 base_color = u_tint * mix(u_root_color, u_tip_color, h);
    base_color *= map_color;
#if defined(FURLAB_ENV) && FURLAB_ENV
    return base_color * (u_ambient * fur_env_diffuse + u_diffuse * diffuse);
#else
    return base_color * (u_ambient + u_diffuse * diffuse);
#endif
}

// Without a map: the multiplications by 1 fold away (they are exact), the same code.
vec3 fur_matte(float h, float diffuse) {
    return fur_matte_mapped(h, diffuse, vec3(1.0));
}

// The inner shells' darkening at height `h`.
float fur_attenuation(float h) {
    return mix(1.0 - u_inner_shadow, 1.0, h);
}

// `h`: height in the coat (0 root, 1 tip); `lean`: normal tilt along (T, B);
// `frame_light`/`frame_half`: (N.L, T.L, B.L) and (N.H, T.H, B.H); `subpixel`: 0
// when strands are resolved, 1 when many share the pixel. Then the tilts average out
// (lean 0) and the lighting is filtered as Toksvig filters normal maps: the averaged
// normal is shorter (u_tilt_spread), which dims the diffuse term and widens and
// lowers the highlight.
vec3 fur_shade_blinn_phong(float h, vec2 lean, vec3 frame_light, vec3 frame_half, float subpixel, vec3 map_color) {
    lean *= 1.0 - subpixel;
    float spread = mix(1.0, u_tilt_spread, subpixel);
    float shininess = spread * u_shininess / (spread + u_shininess * (1.0 - spread));
    float energy = (1.0 + shininess) / (1.0 + u_shininess);
    // Tilted normal n' = N - k (lean.x T + lean.y B), |n'|^2 = 1 + k^2 |lean|^2.
    vec2 k_lean = u_normal_tilt * lean;
    float inv_len = inversesqrt(1.0 + dot(k_lean, k_lean));
    float n_dot_l = (frame_light.x - dot(k_lean, frame_light.yz)) * inv_len;
    float n_dot_h = (frame_half.x - dot(k_lean, frame_half.yz)) * inv_len;

    float diffuse = spread * max(n_dot_l, 0.0);
    // No highlight on the side of the surface turned away from the light.
    float lit_side = step(0.0, frame_light.x);
    float specular = lit_side * energy * mix(1.0, u_tip_gloss, h) * pow(max(n_dot_h, 0.0), shininess);
    return fur_attenuation(h) * (fur_matte_mapped(h, diffuse, map_color) + u_specular * specular * vec3(1.0));
}

// The background polygon compiles without the variant defines: Blinn-Phong's part only.
#if defined(FURLAB_LIGHTING) && FURLAB_LIGHTING
#include "kajiya_kay.glsl"
#endif

// One light's shading of a strand fragment with the chosen model. `lateral`: the
// strand's run along the surface per unit of its height, in the frame's (T, B) (the
// curl of the strands pattern); only Kajiya-Kay, which lights the strand's tangent,
// reads it.
vec3 fur_shade_one(float h, vec2 lean, vec2 lateral, vec3 frame_light, vec3 frame_half, float subpixel,
                   vec3 map_color) {
#if defined(FURLAB_LIGHTING) && FURLAB_LIGHTING
    return fur_shade_kajiya_kay(h, lean, lateral, frame_light, frame_half, subpixel, map_color);
#else
    return fur_shade_blinn_phong(h, lean, frame_light, frame_half, subpixel, map_color);
#endif
}

#if defined(FURLAB_RIG) && FURLAB_RIG
// The fill's [0] and the rim's [1] frame vectors at this fragment, as the key's.
vec3 fur_rig_light[2] = vec3[2](vec3(0.0), vec3(0.0));
vec3 fur_rig_half[2] = vec3[2](vec3(0.0), vec3(0.0));
#endif

#if defined(FURLAB_ENV) && FURLAB_ENV
// The environment's highlight at height `h`: as strong as the model's for a light of
// 1, spread over the lobe (a Phong lobe of exponent e holds 8 pi / (e + 4) of the
// light around it); Kajiya-Kay's second highlight tinted by the coat, as its own.
vec3 fur_env_highlight(float h, vec3 map_color) {
    float tip = mix(1.0, u_tip_gloss, h);
#if defined(FURLAB_LIGHTING) && FURLAB_LIGHTING
    vec3 coat = u_tint * mix(u_root_color, u_tip_color, h) * map_color;
    vec3 strength = u_primary_strength * 25.132741 / (u_primary_gloss + 4.0) * vec3(1.0) +
                    u_secondary_strength * 25.132741 / (u_secondary_gloss + 4.0) * coat;
#else
    vec3 strength = vec3(u_specular * 25.132741 / (u_shininess + 4.0));
#endif
    return fur_attenuation(h) * tip * strength * fur_env_radiance;
}
#endif

// The shading of a strand fragment under the rig and the environment.
vec3 fur_shade_strand(float h, vec2 lean, vec2 lateral, vec3 frame_light, vec3 frame_half, float subpixel,
                      vec3 map_color) {
    vec3 color = fur_shade_one(h, lean, lateral, frame_light, frame_half, subpixel, map_color);
#if FURLAB_KEY_SHADOWED || (defined(FURLAB_RIG) && FURLAB_RIG)
    // The ambient part of one light's shading, which the key's shadow and the rig leave.
    vec3 ambient = fur_attenuation(h) * fur_matte_mapped(h, 0.0, map_color);
#endif
#if FURLAB_KEY_SHADOWED
    // The key's direct light, shadowed by the model and the fur; the ambient and
    // environment are not.
    color = ambient + fur_key_shadow * (color - ambient);
#endif
#if defined(FURLAB_RIG) && FURLAB_RIG
    color = ambient + u_key_light * (color - ambient);
    // A light that is off costs a uniform test, not its shading.
    if (u_fill_light != vec3(0.0))
        color += u_fill_light * (fur_shade_one(h, lean, lateral, fur_rig_light[0], fur_rig_half[0], subpixel,
                                               map_color) - ambient);
    if (u_rim_light != vec3(0.0))
        color += u_rim_light * (fur_shade_one(h, lean, lateral, fur_rig_light[1], fur_rig_half[1], subpixel,
                                              map_color) - ambient);
#endif
#if defined(FURLAB_ENV) && FURLAB_ENV
    color += fur_env_highlight(h, map_color);
#endif
    return color;
}

vec3 fur_shade_mapped(float h, vec2 lean, vec3 frame_light, vec3 frame_half, float subpixel, vec3 map_color) {
    return fur_shade_strand(h, lean, vec2(0.0), frame_light, frame_half, subpixel, map_color);
}

vec3 fur_shade(float h, vec2 lean, vec3 frame_light, vec3 frame_half, float subpixel) {
    return fur_shade_mapped(h, lean, frame_light, frame_half, subpixel, vec3(1.0));
}

#endif
