// layers.glsl: what the fur function needs per shell layer rather than per pixel:
// its threshold and the alpha a pixel full of sub-pixel strands needs. Included by
// the vertex stages (computed once per vertex, passed on) and by fur.glsl.
#ifndef FURLAB_LAYERS_GLSL
#define FURLAB_LAYERS_GLSL

#include "blocks.glsl"

const float kPi = 3.14159265;

// Threshold of a layer, as compared with value / sqrt(f): the seed's
// (2/sqrt(f)) * ((layer-1)/N) at density 1. Per layer, so the vertex stage computes
// it once per vertex instead of every fragment doing it.
float fur_threshold(float layer, float shells) {
    float h = (layer - 1.0) / shells;
    return (2.0 / sqrt(u_frequency)) * (1.0 - u_density * (1.0 - h));
}

// The alpha a pixel full of sub-pixel strands needs at `layer` (see fur_alpha), from
// the CPU's tables: nested when the layer is seen along its normal, independent when
// seen so obliquely (N.V = `facing`) that the view ray crosses each layer at another
// place of the pattern. The phase shift between consecutive layers along the ray is
// the layer spacing times tan(view angle), in texture units (1/pi per model unit),
// times f. Per vertex too.
float fur_layer_shift(float shells, float facing) {
    float c = clamp(abs(facing), 0.05, 1.0);
    return (u_length / shells) * sqrt(1.0 - c * c) / c * u_frequency / kPi;
}

// 1 while consecutive layers show the same place of the pattern along the view ray
// (their strands nest), 0 when they show unrelated places.
float fur_nested(float shells, float facing) {
    return 1.0 - smoothstep(0.1 * kPi, 0.5 * kPi, fur_layer_shift(shells, facing));
}

float fur_subpixel_alpha(float layer, float shells, float facing) {
    int k = clamp(int(layer + 0.5) - 1, 0, 255);
    return mix(u_subpixel_mean[k], u_subpixel_alpha[k], fur_nested(shells, facing));
}

// How much of the light crossing a layer its strands stop, for the key light's opacity
// map (the strand's cosine to the light = `facing`). The coat is strands standing in
// the layer, not a sheet: a light at angle a to them runs tan a across them in the
// layer's height, so it meets tan a times the layer's optical depth (-log(1 - its mean
// coverage)). A light along the strands meets none, a grazing one many (tan capped at
// 8, 83 degrees). shadow.glsl leaves out the layers just above a point, its own
// strand's column.
float fur_light_alpha(float layer, float facing) {
    int k = clamp(int(layer + 0.5) - 1, 0, 255);
    float c = clamp(abs(facing), 0.124, 1.0);
    return 1.0 - pow(1.0 - min(u_subpixel_mean[k], 0.995), sqrt(1.0 - c * c) / c);
}

#endif
