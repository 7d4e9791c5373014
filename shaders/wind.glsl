// wind.glsl: bends a strand with the wind and gravity without stretching it (seed:
// "Vindfunktionen"; gravity is its future work). A strand of length L leaves the
// surface along the normal n and curves with constant curvature towards `bend_dir`,
// turning by `angle` over its length: a circular arc, so the point at height h lies
// at arc length h*L from the root, and consecutive shells stay L/N apart. The lag of
// the fur's inertia (renderer/fur_dynamics.hpp) is one more force on the same arc.

#include "blocks.glsl"  // the wind, gravity and the lag
// Not in a block: a program that never reads the time draws a frame that can be shown
// until something changes (the renderer asks the program whether it is active).
uniform float u_time;

const float kHalfPi = 1.57079633;

// A moving skin's drag at this root (world space, in model units), which the vertex
// stage sets from its a_skin_lag before bending (renderer/renderer_skin.cpp: where
// the clip had the root a moment ago less where it is); zero on a still model.
vec3 fur_skin_drag = vec3(0.0);

// The bend of the strand rooted at `root` (world space) with normal `n`, leaned by the
// comb `comb` (comb.glsl: along the skin, its length the root's lean): the strand is
// one arc in the plane of n and the unit `bend_dir` (perpendicular to n), leaving the
// root at `tilt` from n and turning by `angle` more to the tip. The comb leans the
// root and the wind turns the strand on from there; with both, the plane is their
// sum's, each counting by its part along it. The tip's direction, tilt + angle, is at
// most 90 degrees from n and never below -90: no strand goes under the skin.
void fur_bend(vec3 root, vec3 n, vec3 fallback_dir, vec3 comb, out vec3 bend_dir, out float tilt, out float angle) {
    tilt = 0.0;
    vec3 wind = vec3(0.0);  // the wind's bend: its direction times its angle
#if FURLAB_WIND
    float t = u_time * u_wind_speed * 6.2831853;
    // The coat sways as a whole ...
    float sway = 0.7 + 0.3 * sin(t + dot(root, vec3(0.9, 0.4, 0.7)));
    // ... and gusts move across it: travelling waves that vary over the surface.
    float gust = sin(dot(root, vec3(3.1, 1.7, 2.3)) + 1.9 * t) * sin(dot(root, vec3(-1.3, 2.9, 0.7)) + 1.3 * t + 1.0);
    vec3 wind_dir = length(u_wind_direction) > 0.0 ? normalize(u_wind_direction) : vec3(0.0);
    vec3 force = wind_dir * u_wind_strength * sway * (1.0 + u_wind_turbulence * gust) +
                 vec3(0.0, -1.0, 0.0) * u_gravity;
    // Inertia: tips trail where the frame lags, more the further from the turn's axis.
    force += cross(u_lag_rotation, root - u_lag_center) + u_lag_offset + fur_skin_drag * u_skin_lag;
    vec3 across = force - n * dot(force, n);  // only the part across the strand bends it
    float m = length(across);
    if (dot(comb, comb) == 0.0) {  // uncombed: the wind's arc alone, as before the comb
        bend_dir = m > 1e-6 ? across / m : fallback_dir;
        angle = kHalfPi * min(m, 1.0);
        return;
    }
    if (m > 1e-6) wind = across * (kHalfPi * min(m, 1.0) / m);
#else
    if (dot(comb, comb) == 0.0) {
        bend_dir = fallback_dir;
        angle = 0.0;
        return;
    }
#endif
    vec3 sum = comb + wind;
    float total = length(sum);
    if (total < 1e-6) {  // the wind holds the combed strand upright
        bend_dir = fallback_dir;
        angle = 0.0;
        return;
    }
    bend_dir = sum / total;
    // Past 90 degrees at the tip, lean and bend are scaled back together.
    float scale = min(1.0, kHalfPi / total);
    tilt = dot(comb, bend_dir) * scale;
    angle = total * scale - tilt;
}

// Offset from the root of the point at height fraction h (0..1) of a strand of
// length `len`, and the strand's direction there (fur_bend's arc).
vec3 fur_arc(vec3 n, vec3 bend_dir, float tilt, float angle, float h, float len, out vec3 direction) {
    if (tilt == 0.0) {  // standing at the root: the wind's arc, as before the comb
        float a = angle * h;
        direction = cos(a) * n + sin(a) * bend_dir;
        // sin(a)/angle and (1 - cos(a))/angle, with their limits for a straight strand.
        float along, across;
        if (angle < 1e-3) {
            along = h;
            across = 0.5 * angle * h * h;
        } else {
            along = sin(a) / angle;
            across = (1.0 - cos(a)) / angle;
        }
        return len * (along * n + across * bend_dir);
    }
    float a = tilt + angle * h;
    direction = cos(a) * n + sin(a) * bend_dir;
    // The chord of the arc from tilt to a: its length h sinc(x) (x = angle h / 2),
    // along the arc's middle direction; exact, and stable as the arc straightens.
    float x = 0.5 * angle * h, mid = tilt + x;
    float sinc = abs(x) < 1e-3 ? 1.0 - x * x / 6.0 : sin(x) / x;
    return len * h * sinc * (cos(mid) * n + sin(mid) * bend_dir);
}
