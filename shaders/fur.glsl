// fur.glsl: the seed's fur function with its noise, and its anti-aliased form. Shared
// by the shells, the fins and the tests (one copy of the formula).
//   value     = abs(sin(f*2*s) + sin(f*t))
//   threshold = (2/sqrt(f)) * ((layer-1)/N)          (scaled by `density`, 1 = seed)
//   alpha     = smoothstep(threshold, sharpness*threshold, value/sqrt(f))
// Noise (seed: Perlin noise) displaces (s, t) by up to `noise_distortion` strand
// periods and varies the frequency by `noise_frequency_variation`.

#include "noise.glsl"

uniform float u_frequency;
uniform float u_sharpness;
uniform float u_density;
uniform bool u_antialias;
uniform float u_noise_distortion;
uniform float u_noise_frequency_variation;
uniform bool u_noise_in_shader;
uniform int u_noise_seed;
uniform sampler2D u_noise_texture;  // RGB: two displacement channels, one frequency potential
uniform int u_noise_cells;          // lattice cells per texture tile
// Mean coverage of a shell whose normalised threshold midpoint is i/32, i = 0..32:
// what a pixel holding many sub-pixel strands shows (renderer/coverage.cpp).
uniform float u_coverage_table[33];

const float kPi = 3.14159265;

struct FurSample {
    float sum;     // sin(A) + sin(B); value = abs(sum)
    vec2 phase;    // (A, B) = (2 f s', f t')
};

vec3 fur_noise(vec2 uv) {
    if (u_noise_in_shader) return noise_fbm(uv, u_noise_cells, uint(u_noise_seed));
    return texture(u_noise_texture, uv).rgb;
}

FurSample fur_sample(vec2 uv) {
    float f = u_frequency;
    vec3 n = fur_noise(uv);
    // Displacement in strand periods: pi/f along s (the 2 f s term), 2 pi/f along t.
    vec2 st = uv + u_noise_distortion * n.xy * vec2(kPi / f, 2.0 * kPi / f) * 0.5;
    // Frequency variation through a potential: adding v h P(s, t) to the coordinates
    // changes the local frequency by v h dP/ds, about +-v, without the phase drift
    // that multiplying f by the noise gives far from the origin (h: one noise cell).
    float cell = 1.0 / float(u_noise_cells);
    st += u_noise_frequency_variation * cell * 0.4 * vec2(n.z);
    vec2 phase = vec2(2.0 * f * st.s, f * st.t);
    return FurSample(sin(phase.x) + sin(phase.y), phase);
}

// smoothstep(e0, e1, x) that is also defined for e0 >= e1 (threshold 0: the first
// shell at full density is strand everywhere).
float fur_step(float e0, float e1, float x) {
    if (e1 <= e0) return x >= e0 ? 1.0 : 0.0;
    return smoothstep(e0, e1, x);
}

// Normalised threshold of a layer in [0, 1] (1: nothing passes): the seed's
// (layer-1)/N at density 1.
float fur_threshold(float layer, float shells) {
    float h = (layer - 1.0) / shells;
    return 1.0 - u_density * (1.0 - h);
}

float fur_mean_coverage(float tau) {
    float m = clamp(tau * (1.0 + u_sharpness) * 0.5, 0.0, 1.0) * 32.0;
    int i = int(min(floor(m), 31.0));
    return mix(u_coverage_table[i], u_coverage_table[i + 1], m - float(i));
}

// How much of the pixel's footprint the strands' detail fills: 0 when a strand spans
// many pixels, 1 when many strands share a pixel (phase change of half a period or
// more per pixel).
float fur_subpixel(FurSample s) {
    vec2 w = fwidth(s.phase);
    return smoothstep(0.6, 2.4, max(w.x, w.y));
}

float fur_alpha(FurSample s, float layer, float shells) {
    float f = u_frequency;
    float tau = fur_threshold(layer, shells);
    float threshold = (2.0 / sqrt(f)) * tau;
    float x = abs(s.sum) / sqrt(f);
    if (!u_antialias || threshold <= 0.0) return fur_step(threshold, u_sharpness * threshold, x);
    // Band-limited: widen the edge by the pixel footprint of x (a strand wider than a
    // pixel gets a smooth one-pixel rim), and where strands are smaller than the
    // pixel, fade to the mean coverage a pixel full of them would show. (At threshold
    // 0 there is no edge to widen: x = |...| / sqrt(f) >= 0 passes everywhere.)
    float w = fwidth(x);
    float alpha = fur_step(threshold - 0.5 * w, u_sharpness * threshold + 0.5 * w, x);
    return mix(alpha, fur_mean_coverage(tau), fur_subpixel(s));
}

// d(value)/d(s,t), exact because the function is analytic (unlike a pixel-footprint
// estimate), normalised so a tilt of 1 leans by at most about 45 degrees.
vec2 fur_lean(FurSample s) {
    float sign_g = s.sum >= 0.0 ? 1.0 : -1.0;
    return sign_g * vec2(cos(s.phase.x), 0.5 * cos(s.phase.y));
}
