// displace.glsl: where a vertex of the coat sits and how it is lit, for the vertex
// stages of the shells and the fins: the root in world space, the strand leaned by the
// comb (comb.glsl) and bent by the wind and gravity (wind.glsl) up to height h, and the light and half vectors as dot
// products with the strand's frame (lighting.glsl reads them). Not the layer's
// threshold or sub-pixel alpha, which each stage takes from layers.glsl itself.
#ifndef FURLAB_DISPLACE_GLSL
#define FURLAB_DISPLACE_GLSL

#include "comb.glsl"
#include "wind.glsl"
#include "layers.glsl"
#include "environment.glsl"
#include "shadow.glsl"

// u_model_matrix, u_eye_pos and u_light_dir are in blocks.glsl's frame block.

struct FurPoint {
    vec3 root;     // the strand's root, world space
    vec3 normal;   // the surface normal at the root, world space
    vec3 world;    // the point at height h on the bent strand
    vec3 dir;      // the strand's direction there
    vec3 light;    // (N.L, T.L, B.L), N along the strand
    vec3 halfway;  // (N.H, T.H, B.H)
#if FURLAB_RIG
    vec3 rig_light[2];  // the same for the fill and the rim light
    vec3 rig_half[2];
#endif
#if FURLAB_KEY_SHADOWED
    vec4 shadow_coord;  // shadow.glsl's, of `world`; w: the key's light the fur lets through
#endif
#if FURLAB_ENV
    vec3 env_diffuse;   // environment.glsl's, for the skin's normal
    vec3 env_radiance;  // the light the highlight mirrors
#endif
};

// `tangent`: xyz along +s, w the handedness; `uv`: the root's texture point (the comb
// map's); `h`: 0 root, 1 tip.
FurPoint fur_displace(vec3 position, vec3 normal, vec4 tangent, vec2 uv, float h) {
    FurPoint f;
    mat3 rot = mat3(u_model_matrix);  // rotations only: no inverse-transpose needed
    f.root = (u_model_matrix * vec4(position, 1.0)).xyz;
    f.normal = normalize(rot * normal);
    vec3 t = normalize(rot * tangent.xyz);

    vec3 bend_dir;
    float tilt, angle;
    vec3 comb = fur_comb(f.normal, normalize(t - f.normal * dot(t, f.normal)), tangent.w, uv);
    fur_bend(f.root, f.normal, t, comb, bend_dir, tilt, angle);
    f.world = f.root + fur_arc(f.normal, bend_dir, tilt, angle, h, u_length, f.dir);
    // Shade with the frame turned with the strand. Kajiya-Kay lights the strand itself;
    // Blinn-Phong lights the coat as a surface, whose normal turns with the wind's bend
    // but not with the comb's lean (fur combed flat is lit as the skin under it, not
    // as strands standing on their side).
    vec3 shade = f.dir;
#if !(defined(FURLAB_LIGHTING) && FURLAB_LIGHTING)
    if (tilt != 0.0) shade = cos(angle * h) * f.normal + sin(angle * h) * bend_dir;
#endif
    t = normalize(t - shade * dot(t, shade));
    vec3 b = tangent.w * cross(shade, t);  // along +t

    vec3 l = normalize(u_light_dir);
    vec3 eye = normalize(u_eye_pos - f.world);
    vec3 hv = normalize(l + eye);
    f.light = vec3(dot(shade, l), dot(t, l), dot(b, l));
    f.halfway = vec3(dot(shade, hv), dot(t, hv), dot(b, hv));
#if FURLAB_RIG
    for (int i = 0; i < 2; ++i) {
        vec3 li = normalize(i == 0 ? u_fill_dir : u_rim_dir);
        vec3 hi = normalize(li + eye);
        f.rig_light[i] = vec3(dot(shade, li), dot(t, li), dot(b, li));
        f.rig_half[i] = vec3(dot(shade, hi), dot(t, hi), dot(b, hi));
    }
#endif
#if FURLAB_KEY_SHADOWED
    f.shadow_coord = vec4((u_shadow_matrix * vec4(f.world, 1.0)).xyz, 1.0);
#if FURLAB_SELF_SHADOW && !(defined(FURLAB_OPACITY_PASS) && FURLAB_OPACITY_PASS)
    // Once a vertex: the opacity map is soft (a texel holds many strands), and looked
    // up once a fragment it cost the shells 1.33x the frame, once a vertex 1.1x.
    f.shadow_coord.w = fur_self_shadow_at(f.shadow_coord.xyz, fur_open_depth(length(cross(f.dir, l))));
#endif
#endif
#if FURLAB_ENV
    // From the skin's normal, as the march takes it once a ray (the environment's
    // light changes slowly; the two methods then see the same).
    f.env_diffuse = env_diffuse(f.normal);
    f.env_radiance = env_radiance(env_mirror(f.normal, eye), env_exponent());
#endif
    return f;
}

#endif
