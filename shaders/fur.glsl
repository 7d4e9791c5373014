// fur.glsl: the seed's fur function with its noise, and its anti-aliased form. Shared
// by the shells, the fins and the tests (one copy of the formula).
//   value     = abs(sin(f_s*2*s) + sin(f*t))
// f_s is the frequency rounded to a whole multiple of pi (u_frequency_s, computed once
// on the CPU), so 2 f_s s turns a whole number of times over one unit of s: the
// pattern closes without a seam where a mesh's s wraps from 1 to 0 (the sphere's
// meridian, the teapot's rings and tubes). The t term keeps f, as do the sqrt(f)
// normalisation and the thresholds.
//   threshold = (2/sqrt(f)) * ((layer-1)/N)          (scaled by `density`, 1 = seed)
//   alpha     = smoothstep(threshold, sharpness*threshold, value/sqrt(f))
// Noise (seed: Perlin noise) displaces (s, t) by up to `noise_distortion` strand
// periods and varies the frequency by `noise_frequency_variation`.
// FURLAB_ANTIALIAS, FURLAB_NOISE_IN_SHADER and FURLAB_PATTERN (0 seed, 1 strands) are
// defined (0 or 1) by the renderer from the parameters of the same names: each
// combination is its own program. The strands pattern (strands.glsl) takes the same
// noise-distorted coordinates as the seed's function (fur_distorted_uv).

#include "layers.glsl"
#if FURLAB_NOISE_IN_SHADER
#include "noise.glsl"
#endif

// The settings are in blocks.glsl (through layers.glsl).
uniform sampler2D u_noise_texture;  // RGB: two displacement channels, one frequency potential

#if FURLAB_PATTERN
#include "strands.glsl"
#endif

// sin(x) within 1.1e-3 for any x: x/pi reduced to [-1, 1), a parabola through the
// zeros and peaks, one refinement step. Used by the anti-aliasing taps, which only
// average alpha (their error is under a tenth of an 8-bit step); the pixel centre
// keeps the exact sin, which the tests compare with the seed's formula. Why: on
// llvmpipe (software GL) the taps were about 20 ms of a 110 ms default frame, and
// this took about 7 ms of it off (llvmpipe expands sin into a long polynomial with
// range reduction); on a GPU both are a few instructions.
#ifndef FURLAB_MARCH_PASS
#define FURLAB_MARCH_PASS 0
#endif

float fur_fast_sin(float x) {
    float y = fract(x * (0.5 / kPi) + 0.5) * 2.0 - 1.0;
    float p = 4.0 * y * (1.0 - abs(y));
    return p + 0.225 * p * (abs(p) - 1.0);
}

struct FurSample {
    float sum;     // sin(A) + sin(B); value = abs(sum)
    vec2 phase;    // (A, B) = (2 f s', f t')
};

vec3 fur_noise(vec2 uv) {
#if FURLAB_NOISE_IN_SHADER
    return noise_fbm(uv, u_noise_cells, uint(u_noise_seed));
#else
    return texture(u_noise_texture, uv).rgb * 2.0 - 1.0;  // stored as (n + 1) / 2
#endif
}

// The texture coordinates the pattern is evaluated at: displaced by the noise.
vec2 fur_distorted_uv(vec2 uv) {
    float f = u_frequency, fs = u_frequency_s;
#if !FURLAB_NOISE
    return uv;
#endif
    vec3 n = fur_noise(uv);
    // Displacement in strand periods: pi/f_s along s (the 2 f_s s term), 2 pi/f along t.
    vec2 st = uv + u_noise_distortion * n.xy * vec2(kPi / fs, 2.0 * kPi / f) * 0.5;
    // Frequency variation through a potential: adding v h P(s, t) to the coordinates
    // changes the local frequency by v h dP/ds, about +-v, without the phase drift
    // that multiplying f by the noise gives far from the origin (h: one noise cell).
    float cell = 1.0 / float(u_noise_cells);
    st += u_noise_frequency_variation * cell * 0.4 * vec2(n.z);
    return st;
}

FurSample fur_sample(vec2 uv) {
    float f = u_frequency, fs = u_frequency_s;
#if !FURLAB_NOISE
    return FurSample(sin(2.0 * fs * uv.s) + sin(f * uv.t), vec2(2.0 * fs * uv.s, f * uv.t));
#endif
    vec2 st = fur_distorted_uv(uv);
    vec2 phase = vec2(2.0 * fs * st.s, f * st.t);
    return FurSample(sin(phase.x) + sin(phase.y), phase);
}

// smoothstep(e0, e1, x) that is also defined for e0 >= e1 (threshold 0: the first
// shell at full density is strand everywhere).
float fur_step(float e0, float e1, float x) {
    if (e1 <= e0) return x >= e0 ? 1.0 : 0.0;
    return smoothstep(e0, e1, x);
}

float fur_layer_alpha(float sum, float threshold) {
    return fur_step(threshold, u_sharpness * threshold, abs(sum) / sqrt(u_frequency));
}

// Alpha of a shell fragment; `threshold` and `subpixel_alpha` come from the vertex
// stage. Plain: the seed's smoothstep at the pixel centre. Band-limited, by how many
// strands the pixel holds (`footprint`, the phase change across the pixel, is
// returned for the lighting): one sample while a strand spans more than about two
// dozen pixels (a quarter radian of phase a pixel); the mean of four samples over the pixel (a rotated grid placed with
// the phase's screen derivatives) when strands are a few pixels wide; and when many
// strands share the pixel, the alpha that makes the stack of shells show the
// pattern's mean (renderer/coverage.cpp).
// Measured at the default look and rejected (each raised the error): widening the
// smoothstep by the footprint (the widened rims compound over the layers); weighting
// each sample by the transparency of the layers above it (parallax makes the layers
// see other places of the pattern); averaging the samples' strand normals.
// fur_alpha_with: the same with the phase's screen derivatives given (the marched
// pass, which cannot take them inside its loop: coat.glsl).
//
// The marched pass evaluates ~20 layers a pixel where a shell fragment evaluates one,
// so four taps a layer were half its frame (docs/speed.md). While strands are a few
// pixels wide (footprint under kMarchTapsFrom) it filters in closed form instead:
// fur_layer_alpha_filtered. Past that the value is far from quadratic across the
// pixel and the taps stay: this split kept the march's AA error, shimmer and
// difference from the shells as they were with taps everywhere (all-closed-form
// raised the cube's difference from 11.6 to 19.8, of 255).
const float kMarchTapsFrom = 1.5;

// The integral of smoothstep in its own unit: 0 below 0, x - 1/2 above 1.
float fur_step_integral(float x) {
    x = max(x, 0.0);
    return x < 1.0 ? x * x * x * (1.0 - 0.5 * x) : x - 0.5;
}

// fur_layer_alpha box-filtered over the pixel. Across the pixel (x, y in -1/2..1/2)
// the value is v0 + g.(x, y) + a quadratic term, from the function's own gradient
// and curvature in phase space mapped by the phase's derivatives. That spread is
// stood in for by a box of the same mean and variance (linear part: |g|^2 / 12;
// quadratic: about (sum |sin| |d phase|^2)^2 / 720), and the smoothstep's integral
// over the box gives the filtered alpha. The quadratic part matters at a strand's
// tip, the peak of v, where the upper layers' rims lie and the gradient vanishes.
float fur_layer_alpha_filtered(FurSample s, float threshold, vec2 dx, vec2 dy) {
    float inv_sqrt_f = inversesqrt(u_frequency);
    float sign_g = s.sum >= 0.0 ? 1.0 : -1.0;
    vec2 slope = sign_g * vec2(fur_fast_sin(s.phase.x + 0.5 * kPi), fur_fast_sin(s.phase.y + 0.5 * kPi));
    vec2 curv = -sign_g * vec2(fur_fast_sin(s.phase.x), fur_fast_sin(s.phase.y));
    vec2 sq = vec2(dx.x * dx.x + dy.x * dy.x, dx.y * dx.y + dy.y * dy.y);
    vec2 g = vec2(dot(slope, dx), dot(slope, dy));
    float spread = dot(abs(curv), sq);
    float width = sqrt(dot(g, g) + spread * spread / 60.0) * inv_sqrt_f;
    float v = (abs(s.sum) + dot(curv, sq) / 24.0) * inv_sqrt_f;
    float e0 = threshold, e1 = u_sharpness * threshold;
    if (width < 1e-5) return fur_step(e0, e1, v);
    if (e1 <= e0) return clamp((v - e0) / width + 0.5, 0.0, 1.0);
    float scale = 1.0 / (e1 - e0), half_w = 0.5 * width * scale, t = (v - e0) * scale;
    return (fur_step_integral(t + half_w) - fur_step_integral(t - half_w)) / (2.0 * half_w);
}

float fur_alpha_with(FurSample s, float threshold, float subpixel_alpha, vec2 dx, vec2 dy, out float footprint) {
    float alpha = fur_layer_alpha(s.sum, threshold);
    footprint = 0.0;
#if FURLAB_ANTIALIAS
    footprint = max(abs(dx.x) + abs(dy.x), abs(dx.y) + abs(dy.y));
    bool closed_form = false;
#if FURLAB_MARCH_PASS
    // Either filter in a block of its own, not the taps after a return (llvmpipe would
    // run them masked for every pixel: coat.glsl says why).
    closed_form = footprint > 0.25 && footprint < kMarchTapsFrom && threshold > 0.0;
    if (closed_form)
        alpha = mix(alpha, fur_layer_alpha_filtered(s, threshold, dx, dy), smoothstep(0.25, 0.75, footprint));
#endif
    // The taps lie within 0.375 of a pixel of the centre, so the sum moves by at most
    // 0.75 footprint across them: far below the rim (most fragments of the upper
    // layers) they would all give 0, far above it all 1, and they are skipped.
    float scaled = abs(s.sum) / sqrt(u_frequency), reach = 0.75 * footprint / sqrt(u_frequency);
    bool rim = scaled + reach > threshold && scaled - reach < u_sharpness * threshold;
    if (!closed_form && footprint > 0.25 && threshold > 0.0 && (rim || footprint > 6.0)) {
        const vec2 taps[4] = vec2[4](vec2(0.125, 0.375), vec2(0.375, -0.125), vec2(-0.125, -0.375), vec2(-0.375, 0.125));
        float sum = 0.0;
        for (int i = 0; i < 4; ++i) {
            vec2 p = s.phase + taps[i].x * dx + taps[i].y * dy;
            sum += fur_layer_alpha(fur_fast_sin(p.x) + fur_fast_sin(p.y), threshold);
        }
        alpha = mix(alpha, 0.25 * sum, smoothstep(0.25, 0.75, footprint));
        alpha = mix(alpha, subpixel_alpha, smoothstep(6.0, 24.0, footprint));
    }
#endif
    return alpha;
}

float fur_alpha(FurSample s, float threshold, float subpixel_alpha, out float footprint) {
    return fur_alpha_with(s, threshold, subpixel_alpha, dFdx(s.phase), dFdy(s.phase), footprint);
}

// 0 while strands are resolved, 1 when so many share a pixel that their lighting
// must be averaged (lighting.glsl).
float fur_subpixel(float footprint) {
    return smoothstep(3.0, 12.0, footprint);
}

// d(value)/d(s,t), exact because the function is analytic (unlike a pixel-footprint
// estimate), normalised so a tilt of 1 leans by at most about 45 degrees.
vec2 fur_lean(FurSample s) {
    float sign_g = s.sum >= 0.0 ? 1.0 : -1.0;
    return sign_g * vec2(cos(s.phase.x), 0.5 * cos(s.phase.y));
}
