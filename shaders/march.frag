#version 330 core
// march.frag: the marched method. One fragment of the outermost shell walks its view
// ray down through the same layer heights the shells method draws, evaluates the coat
// there (coat.glsl: the same fur function, maps, lighting and anti-aliasing), and
// composites front to back, stopping once the pixel is opaque, when the ray reaches
// the skin (the base pass's depth), or when it leaves the coat without reaching it
// (its transmittance is then the alpha over what lies behind).
//
// Where a ray crosses a layer: in the surface's frame at the hull point, the ray
// descends c = cos(ray, normal) per unit of its length and runs sin along the surface,
// which curves away by kappa (the normal curvature along that run, from the normal's
// screen derivatives): the depth below the hull after a distance t is
// c t - kappa (sin t)^2 / 2. A flat step (kappa 0) sends grazing rays through the
// model; with the curvature they skim the coat and leave it, as on the shells' contour.
// The layer's texture point is the hull's plus the run mapped through the texture
// coordinates' derivatives, less the wind's lateral offset of the strand at that
// height (wind.glsl's arc), so the root whose bent strand passes there is evaluated.
// A pass may walk only a range of the layers: a look of several coats marches each
// coat's layers in height slabs, bottom slab first, each drawn over the last.
// Not here: the skin (the base pass), fins and post.

#define FURLAB_MARCH_PASS 1
#include "displace.glsl"
#include "coat.glsl"

in vec3 v_hull;
in vec3 v_normal;
in vec4 v_tangent;
in vec3 v_bend;
in float v_tilt;
in vec2 v_uv;

uniform sampler2D u_base_depth;  // the base pass's depth (1: no skin at this pixel)
uniform mat4 u_inv_view_proj;
uniform vec2 u_target_size;
// The layers this pass walks, from the top down: the whole coat (u_shells .. 1), or,
// for a look of several coats, one height slab's (renderer_coats.cpp).
uniform int u_march_top;
uniform int u_march_bottom;

out vec4 frag_color;

// Where s or t wraps from 1 to 0 (the sphere's meridian, the teapot's rings) the plain
// derivative spans the whole texture: the wrapped coordinate's is then the smaller,
// and the right one.
vec2 smaller(vec2 a, vec2 b) {
    return vec2(abs(a.x) <= abs(b.x) ? a.x : b.x, abs(a.y) <= abs(b.y) ? a.y : b.y);
}
vec2 uv_dfdx(vec2 uv) { return smaller(dFdx(uv), dFdx(fract(uv + 0.5))); }
vec2 uv_dfdy(vec2 uv) { return smaller(dFdy(uv), dFdy(fract(uv + 0.5))); }

// The ray's distance to the depth `dep` below the hull, where the depth after a
// distance t is c t - a_curve t^2; < 0: it never gets there. The smaller root, in the
// form that stays exact as a_curve goes to 0.
float ray_to_depth(float dep, float c, float a_curve) {
    float disc = c * c - 4.0 * a_curve * dep;
    return disc < 0.0 || c <= 0.0 ? -1.0 : 2.0 * dep / (c + sqrt(disc));
}

// A ray's crossing of the depth `dep` below the hull: the texture point's offset from
// the hull's, p t foot (p: its change per unit of the ray's run, foot: the roots'
// crowding over a convex surface). A ray that never gets that deep: its deepest point,
// so that the offset (and a neighbour's difference to it) stays continuous where rays
// start to miss.
struct Ray {
    float c, a_curve, kc;
    vec2 p;
};
vec2 ray_offset(Ray r, float dep) {
    float t = ray_to_depth(dep, r.c, r.a_curve);
    if (t < 0.0) t = r.a_curve > 0.0 ? 0.5 * max(r.c, 0.0) / r.a_curve : 0.0;
    return r.p * (t / max(1.0 - r.kc * t, 0.25));
}

void main() {
    vec3 n = normalize(v_normal);
    vec3 d = normalize(v_hull - u_eye_pos);
    float c = -dot(d, n);
    // Every screen derivative before the loop (see coat.glsl).
    vec3 hull_dx = dFdx(v_hull), hull_dy = dFdy(v_hull);
    vec3 e1 = hull_dx, e2 = hull_dy;
    vec2 uv_dx = uv_dfdx(v_uv), uv_dy = uv_dfdy(v_uv);
    vec3 n_dx = dFdx(n), n_dy = dFdy(n);
    // A vector w along the surface is a e1 + b e2 with (a, b) = inverse(G) (e1.w, e2.w),
    // G the Gram matrix of e1, e2 projected into the tangent plane; then w changes the
    // texture point by a uv_dx + b uv_dy and the normal by a n_dx + b n_dy.
    e1 -= n * dot(n, e1);
    e2 -= n * dot(n, e2);
    float g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2);
    float det = g11 * g22 - g12 * g12;
    mat2 g_inv = det > 1e-20 ? mat2(g22, -g12, -g12, g11) / det : mat2(0.0);
    vec3 run = d + n * c;  // the ray's part along the surface: length sin
    float sin_r = length(run);
    vec3 run_dir = sin_r > 1e-6 ? run / sin_r : vec3(0.0);
    vec2 w_run = g_inv * vec2(dot(e1, run_dir), dot(e2, run_dir));
    vec2 uv_per_run = w_run.x * uv_dx + w_run.y * uv_dy;
    float kappa = dot(run_dir, w_run.x * n_dx + w_run.y * n_dy);
    // The strand's arc (wind.glsl): from `tilt` at the root (the comb's lean) turning
    // by `angle` to the tip, in the plane of n and bend_dir.
    float total = length(v_bend);
    vec3 t0 = normalize(v_tangent.xyz - n * dot(n, v_tangent.xyz));
    vec3 bend_dir = total > 1e-6 ? v_bend / total : t0;
    float tilt = v_tilt, angle = total - tilt;
    float ct = cos(tilt), st = sin(tilt);
    vec2 w_bend = g_inv * vec2(dot(e1, bend_dir), dot(e2, bend_dir));
    // The bend offset is measured at the roots, which lie 1 / (1 - kappa length) closer
    // together than the hull's points over a convex surface.
    vec2 uv_per_bend = (w_bend.x * uv_dx + w_bend.y * uv_dy) / max(1.0 - kappa * u_length, 0.25);
    float a_curve = 0.5 * kappa * sin_r * sin_r;
    // The rays of the next pixel across and up, from this pixel's hull point, normal
    // and texture point moved by their screen derivatives, mapped with this pixel's
    // frame. Each layer's texture point for them, less its own, is the layer's
    // footprint across the pixel: what the shells' dFdx of the same layer measures.
    // (Mixing the hull's and the root's derivatives by depth overstated it on the
    // contour, where the root point of a grazing ray races across the texture while
    // the upper layers, where the ray turns opaque, do not.)
    Ray ray = Ray(c, a_curve, kappa * c, uv_per_run * sin_r);
    Ray rays[2];
    for (int i = 0; i < 2; ++i) {
        vec3 hull_i = v_hull + (i == 0 ? hull_dx : hull_dy);
        vec3 n_i = normalize(n + (i == 0 ? n_dx : n_dy));
        vec3 d_i = normalize(hull_i - u_eye_pos);
        float c_i = -dot(d_i, n_i);
        vec3 run_i = d_i + n_i * c_i;
        vec2 w_i = g_inv * vec2(dot(e1, run_i), dot(e2, run_i));
        rays[i] = Ray(c_i, 0.5 * kappa * dot(run_i, run_i), kappa * c_i, w_i.x * uv_dx + w_i.y * uv_dy);
    }

    // The texture point's footprint at the root depth: the largest of any layer's (the
    // parallax widens it with depth), for the bare-layer skipping's bound.
    float t_root = ray_to_depth(u_length, c, a_curve);
    if (t_root < 0.0) t_root = a_curve > 0.0 ? 0.5 * max(c, 0.0) / a_curve : 0.0;
    float foot_root = 1.0 / max(1.0 - kappa * c * t_root, 0.25);
    vec2 root_off = ray_offset(ray, u_length);
    vec2 root_dx = uv_dx + ray_offset(rays[0], u_length) - root_off;
    vec2 root_dy = uv_dy + ray_offset(rays[1], u_length) - root_off;

    if (c <= 0.0) discard;  // the hull seen from behind its own tangent plane
    float t_skin = 1e9;
    float base_depth = texelFetch(u_base_depth, ivec2(gl_FragCoord.xy), 0).r;
    if (base_depth < 1.0) {
        vec4 clip = vec4(vec3(gl_FragCoord.xy / u_target_size, base_depth) * 2.0 - 1.0, 1.0);
        vec4 world = u_inv_view_proj * clip;
        t_skin = dot(world.xyz / world.w - v_hull, d);
    }

    float shells = float(max(u_shells, 1));
    vec3 l = normalize(u_light_dir);
    vec3 hv = normalize(l - d);  // every point of the ray sees the eye along -d
#if FURLAB_KEY_SHADOWED
    vec3 hull_light = (u_shadow_matrix * vec4(v_hull, 1.0)).xyz;
    float model_light = 1.0;
#if FURLAB_SHADOWS
    // Once a ray, where it enters the coat: a shadow's edge is wider than the coat is deep.
    model_light = fur_shadow_at(hull_light);
#endif
    fur_key_shadow = model_light;
#if FURLAB_SELF_SHADOW
    // The opacity map read twice a ray, where it enters the coat and at its root depth,
    // and between the two at each layer, by its distance along the ray (the ray crosses
    // a few of the map's texels); the layer's own position in the map is exact (the
    // map is orthographic: it moves by self_step a unit of the ray).
    vec3 self_step = mat3(u_shadow_matrix) * d;
    vec3 root_light = hull_light + self_step * t_root;
    vec2 self_front = vec2(texture(u_opacity_front, hull_light.xy).r, texture(u_opacity_front, root_light.xy).r);
    vec4 self_tau = texture(u_opacity_map, hull_light.xy), self_tau_root = texture(u_opacity_map, root_light.xy);
    float self_inv_t = 1.0 / max(t_root, 1e-6);
    float self_open = fur_open_depth(length(cross(n, l)));
#endif
#endif
#if FURLAB_ENV
    // Once a ray, from the surface under it: the environment changes slowly along it.
    fur_env_diffuse = env_diffuse(n);
    fur_env_radiance = env_radiance(env_mirror(n, -d), env_exponent());
#endif
#if FURLAB_RIG
    vec3 rig_l[2], rig_h[2];
    for (int i = 0; i < 2; ++i) {
        rig_l[i] = normalize(i == 0 ? u_fill_dir : u_rim_dir);
        rig_h[i] = normalize(rig_l[i] - d);
    }
#endif
    // The strand's direction is at tilt + angle * h from n (wind.glsl's arc): from the
    // tip down, one rotation by angle / shells a layer.
    vec2 step_turn = vec2(cos(angle / shells), sin(angle / shells));
    // The shading frame of a layer, (shade, tt, bb), turns with the strand in the plane
    // of n and bend_dir: shade = u n + v bend_dir, tt = t0 less its part along shade,
    // normalised, bb = w shade x tt. Its dot products with a light's vectors are then
    // linear in (u, v) over five numbers a light, taken here once a ray (the loop
    // normalised, crossed and dotted three vectors a layer a light: docs/speed.md).
    float bend_facing = -dot(bend_dir, d);
    float nb = dot(n, bend_dir), t0n = dot(t0, n), t0b = dot(t0, bend_dir);
    vec3 n_t0 = cross(n, t0), b_t0 = cross(bend_dir, t0);
    // Per light: (n.X, bend_dir.X, t0.X) and w (n x t0 . X, bend_dir x t0 . X).
#define FRAME_OF(X, a, b) vec3 a = vec3(dot(n, X), dot(bend_dir, X), dot(t0, X)); vec2 b = v_tangent.w * vec2(dot(n_t0, X), dot(b_t0, X))
    FRAME_OF(l, key_a, key_c);
    FRAME_OF(hv, half_a, half_c);
#if FURLAB_RIG
    FRAME_OF(rig_l[0], fill_a, fill_c);
    FRAME_OF(rig_h[0], fill_half_a, fill_half_c);
    FRAME_OF(rig_l[1], rim_a, rim_c);
    FRAME_OF(rig_h[1], rim_half_a, rim_half_c);
#endif
    // (The parentheses keep the whole coat's first turn exactly angle: top / shells is 1.)
    float angle_top = tilt + angle * (float(u_march_top) / shells);
    vec2 turn = vec2(cos(angle_top), sin(angle_top));
    vec3 color = vec3(0.0);
    float transmit = 1.0;
#if !FURLAB_PATTERN && !FURLAB_MAPS
    // Skipping bare layers exactly. A seed layer is transparent where value/sqrt(f) plus
    // the anti-aliasing taps' reach stays under its threshold (fur.glsl). Going down a
    // layer lowers the threshold by thr_step and moves the texture point by at most
    // uv_step, which changes value/sqrt(f) by at most `lip` (sin's slope is at most 1;
    // the noise's own slope bounded too): so from a bare layer with `room` under its
    // threshold, the next room / (lip + thr_step) layers are bare as well, and are not
    // evaluated. Looking down on the coat, a ray between strands jumps to the height
    // where the next strand can start instead of testing every layer on the way.
    vec2 phase_scale = vec2(2.0 * u_frequency_s, u_frequency);
    float inv_sqrt_f = inversesqrt(u_frequency);
    // d t / d depth grows as the ray flattens towards its deepest point: its largest
    // value over the coat is at the top (concave) or at the root depth (convex).
    float disc_root = c * c - 4.0 * a_curve * u_length;
    float dt_ddep = disc_root > 0.0 ? max(1.0 / max(c, 1e-4), inversesqrt(disc_root)) : 1e9;
    float foot_max = max(foot_root, 1.0);
    vec2 uv_step = abs(uv_per_run) * (sin_r * dt_ddep * foot_max * foot_max * u_length / shells) +
                   abs(uv_per_bend) * (u_length * sin(min(max(abs(tilt), abs(tilt + angle)), kHalfPi)) / shells);
    float lip = dot(phase_scale, uv_step);
#if FURLAB_NOISE
    // The noise texture's slope: at most about 3 per cell of its lattice.
    float noise_slope = 3.0 * float(u_noise_cells);
    lip += noise_slope * (uv_step.x + uv_step.y) *
           (2.0 * kPi * u_noise_distortion + 0.4 * u_noise_frequency_variation / float(u_noise_cells) * (phase_scale.x + phase_scale.y));
#endif
    lip *= inv_sqrt_f;
    float thr_step = 2.0 * u_density * inv_sqrt_f / shells;
    vec2 fp = max(abs(uv_dx) + abs(uv_dy), abs(root_dx) + abs(root_dy)) * phase_scale;
    float footprint_max = FURLAB_ANTIALIAS != 0 ? max(fp.x, fp.y) : 0.0;
    // How far the anti-aliasing reaches: the taps' 0.75 footprint, or the closed-form
    // filter's box (fur.glsl), whose half-width is at most fp sqrt(1 + fp^2/60) and
    // whose mean moves by at most fp^2/12 (|gradient| <= 2 fp, curvature spread <= 2 fp^2).
    float fp_closed = min(footprint_max, kMarchTapsFrom);
    float reach = max(0.75 * footprint_max, fp_closed * sqrt(1.0 + fp_closed * fp_closed / 60.0) +
                                                fp_closed * fp_closed / 12.0) * inv_sqrt_f;
    // Past 6 the anti-aliasing shows every layer's mean coverage: nothing is bare.
    bool can_skip = dt_ddep < 1e8 && footprint_max <= 6.0;
#endif
    for (int layer = u_march_top; layer >= u_march_bottom; --layer) {
        float h = float(layer) / shells;
        // (sin(tilt + angle h) - sin(tilt)) / angle and (cos(tilt) - cos(...)) / angle,
        // with their limits to second order for a straight strand.
        float along = abs(angle) < 1e-3 ? h * ct - 0.5 * angle * h * h * st : (turn.y - st) / angle;
        float across = abs(angle) < 1e-3 ? h * st + 0.5 * angle * h * h * ct : (ct - turn.x) / angle;
        float dep = u_length * (1.0 - along);
        float t = ray_to_depth(dep, c, a_curve);
        if (t < 0.0 || t > t_skin) break;  // left the coat, or reached the skin
        float foot = 1.0 / max(1.0 - kappa * c * t, 0.25);
        vec2 offset = ray.p * (t * foot);
        vec2 uv = v_uv + offset - uv_per_bend * (u_length * across);
        float threshold = fur_threshold(float(layer), shells);
        FurSample s = coat_sample(uv);
#if !FURLAB_PATTERN && !FURLAB_MAPS
        if (can_skip) {
            float room = threshold - abs(s.sum) * inv_sqrt_f - reach;
            if (room >= 0.0) {
                layer -= int(room / (lip + thr_step));  // and the loop's own step
                float a = tilt + angle * float(layer - 1) / shells;
                turn = vec2(cos(a), sin(a));  // where the next layer evaluated turns
                continue;
            }
        }
#endif
        // The frame turned with the strand, as fur_displace() turns it (Blinn-Phong's
        // without the comb's lean: turned back by tilt).
#if FURLAB_LIGHTING
        vec2 uv_shade = turn;
#else
        vec2 uv_shade = vec2(turn.x * ct + turn.y * st, turn.y * ct - turn.x * st);
#endif
        float facing = turn.x * c + turn.y * bend_facing;  // the strand's direction . (-d)
        turn = vec2(turn.x * step_turn.x + turn.y * step_turn.y, turn.y * step_turn.x - turn.x * step_turn.y);
        // tt = (t0 - q shade) / |t0 - q shade|, q = t0 . shade; bb = w shade x t0 / |...|.
        float q = uv_shade.x * t0n + uv_shade.y * t0b;
        float shade_sq = dot(uv_shade, uv_shade) + 2.0 * uv_shade.x * uv_shade.y * nb;
        float inv_tt = inversesqrt(max(1.0 - 2.0 * q * q + q * q * shade_sq, 1e-8));
#define FRAME_AT(a, b) vec3(dot(uv_shade, a.xy), (a.z - q * dot(uv_shade, a.xy)) * inv_tt, dot(uv_shade, b) * inv_tt)
        vec3 frame_light = FRAME_AT(key_a, key_c), frame_half = FRAME_AT(half_a, half_c);
#if FURLAB_RIG
        fur_rig_light[0] = FRAME_AT(fill_a, fill_c);
        fur_rig_half[0] = FRAME_AT(fill_half_a, fill_half_c);
        fur_rig_light[1] = FRAME_AT(rim_a, rim_c);
        fur_rig_half[1] = FRAME_AT(rim_half_a, rim_half_c);
#endif
        vec2 duv_dx = uv_dx + ray_offset(rays[0], dep) - offset, duv_dy = uv_dy + ray_offset(rays[1], dep) - offset;
#if !FURLAB_PATTERN && !FURLAB_MAPS
        // Read only past a footprint of 6 (fur_alpha_with): where this ray's (a margin below
        // it) stays under, not looked up (its two table reads were 5% of the march).
        float subpixel_alpha = footprint_max > 4.5 ? fur_subpixel_alpha(float(layer), shells, facing) : 0.0;
#else
        float subpixel_alpha = fur_subpixel_alpha(float(layer), shells, facing);
#endif
#if FURLAB_SELF_SHADOW
        float self_f = min(t * self_inv_t, 1.0);
        float self_depth = hull_light.z + self_step.z * t - mix(self_front.x, self_front.y, self_f) - self_open;
        fur_key_shadow = model_light * exp(-u_self_shadow * fur_optical_depth(mix(self_tau, self_tau_root, self_f),
                                                                              u_opacity_bounds, self_depth));
#endif
        vec4 coat = coat_layer_sampled(uv, s, float(layer), threshold, subpixel_alpha, frame_light, frame_half, true,
                                       duv_dx, duv_dy);
        color += transmit * coat.a * coat.rgb;
        transmit *= 1.0 - coat.a;
        if (transmit < 1.0 / 255.0) break;
    }
    frag_color = vec4(color, 1.0 - transmit);
}
