// fur.glsl: the seed's fur function with its noise, and its anti-aliased form. Shared
// by the shells, the fins and the tests (one copy of the formula).
//   value     = abs(sin(f*2*s) + sin(f*t))
//   threshold = (2/sqrt(f)) * ((layer-1)/N)          (scaled by `density`, 1 = seed)
//   alpha     = smoothstep(threshold, sharpness*threshold, value/sqrt(f))
// Noise (seed: Perlin noise) displaces (s, t) by up to `noise_distortion` strand
// periods and varies the frequency by `noise_frequency_variation`.
// FURLAB_ANTIALIAS and FURLAB_NOISE_IN_SHADER are defined (0 or 1) by the renderer
// from the parameters of the same names: each combination is its own program.

#if FURLAB_NOISE_IN_SHADER
#include "noise.glsl"
#endif

uniform float u_frequency;
uniform float u_sharpness;
uniform float u_density;
uniform float u_noise_distortion;
uniform float u_noise_frequency_variation;
uniform int u_noise_seed;
uniform sampler2D u_noise_texture;  // RGB: two displacement channels, one frequency potential
uniform int u_noise_cells;          // lattice cells per texture tile
// Alpha of shell k (index k-1) for a pixel holding many sub-pixel strands, such that
// the blended stack shows the pattern's average (renderer/coverage.cpp).
uniform float u_subpixel_alpha[256];
// ... and each layer's mean coverage alone, for oblique views (see fur_alpha).
uniform float u_subpixel_mean[256];
uniform float u_length;
uniform int u_shells;

const float kPi = 3.14159265;

struct FurSample {
    float sum;     // sin(A) + sin(B); value = abs(sum)
    vec2 phase;    // (A, B) = (2 f s', f t')
};

vec3 fur_noise(vec2 uv) {
#if FURLAB_NOISE_IN_SHADER
    return noise_fbm(uv, u_noise_cells, uint(u_noise_seed));
#else
    return texture(u_noise_texture, uv).rgb;
#endif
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

// Phase change of the pattern across one pixel (radians; 2 pi = one strand period).
float fur_footprint(FurSample s) {
    vec2 w = fwidth(s.phase);
    return max(w.x, w.y);
}

// 0 while strands span several pixels, 1 when so many share a pixel that even four
// samples of it alias: then only the pattern's mean is right.
float fur_subpixel(FurSample s) {
    return smoothstep(3.0, 12.0, fur_footprint(s));
}

float fur_layer_alpha(float sum, float threshold) {
    float f = u_frequency;
    return fur_step(threshold, u_sharpness * threshold, abs(sum) / sqrt(f));
}

// Alpha of a shell fragment. Plain: the seed's smoothstep at the pixel centre.
// Band-limited, by how many strands the pixel holds: one sample while a strand spans
// more than about eight pixels; the mean of four samples over the pixel (a rotated
// grid, placed with the phase's screen derivatives) when strands are a few pixels
// wide; and, when many strands share the pixel, the alpha that makes the stack of
// shells show the pattern's mean (a pixel's true average, see renderer/coverage.cpp).
// Widening the smoothstep by the footprint instead was measured to raise the error:
// the widened rims compound over the layers.
// `facing`: N.V. Seen obliquely, the view ray crosses each layer at another place of
// the pattern, so the layers' coverages are independent and each layer's own mean is
// the right alpha; seen along the normal they are nested (see renderer/coverage.cpp).
float fur_alpha(FurSample s, float layer, float shells, float facing) {
    float f = u_frequency;
    float threshold = (2.0 / sqrt(f)) * fur_threshold(layer, shells);
    float alpha = fur_layer_alpha(s.sum, threshold);
#if !FURLAB_ANTIALIAS
    return alpha;
#else
    if (threshold <= 0.0) return alpha;
    vec2 dx = dFdx(s.phase), dy = dFdy(s.phase);
    float footprint = max(abs(dx.x) + abs(dy.x), abs(dx.y) + abs(dy.y));
    if (footprint > 0.5) {
        const vec2 taps[4] = vec2[4](vec2(0.125, 0.375), vec2(0.375, -0.125), vec2(-0.125, -0.375), vec2(-0.375, 0.125));
        float sum = 0.0;
        for (int i = 0; i < 4; ++i) {
            vec2 p = s.phase + taps[i].x * dx + taps[i].y * dy;
            sum += fur_layer_alpha(sin(p.x) + sin(p.y), threshold);
        }
        alpha = mix(alpha, 0.25 * sum, smoothstep(0.5, 1.0, footprint));
    }
    int k = clamp(int(layer) - 1, 0, 255);
    // Phase shift between consecutive layers along the view ray: the layer spacing
    // times tan(view angle), in texture units (1 / pi per model unit) times f.
    float c = clamp(abs(facing), 0.05, 1.0);
    float shift = (u_length / shells) * sqrt(1.0 - c * c) / c * f / kPi;
    float mean = mix(u_subpixel_alpha[k], u_subpixel_mean[k], smoothstep(0.1 * kPi, 0.5 * kPi, shift));
    return mix(alpha, mean, smoothstep(6.0, 24.0, footprint));
#endif
}

// d(value)/d(s,t), exact because the function is analytic (unlike a pixel-footprint
// estimate), normalised so a tilt of 1 leans by at most about 45 degrees.
vec2 fur_lean(FurSample s) {
    float sign_g = s.sum >= 0.0 ? 1.0 : -1.0;
    return sign_g * vec2(cos(s.phase.x), 0.5 * cos(s.phase.y));
}
