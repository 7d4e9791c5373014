// grade.glsl: the last step of a frame lit in linear light (lighting_space=linear):
// the fur's light, times 2^exposure, through the tone curve, sRGB-encoded, and laid
// over the background colour as the panel shows it. Mirrors params/color_space.cpp
// (the tests compare the two). The scene holds the fur premultiplied over black
// with its coverage in alpha, so the fur's own colour is rgb / a. It is laid over the
// background after the curve, as light (a contour pixel half covered shows the mean
// of the two lights, as a supersampled frame does), so the background is exactly the
// colour chosen, whatever the exposure or curve. With the environment as the backdrop
// (u_backdrop_mode 1 sharp, 2 blurred) the background is the panorama seen along the
// pixel's view ray instead: light, so exposed and curved as the fur is.
// Not here: blurring (blur.frag), the display lighting space (no grade at all).
#ifndef FURLAB_GRADE_GLSL
#define FURLAB_GRADE_GLSL

uniform int u_grade;              // 1: linear light in, graded out; 0: as it is
uniform float u_exposure_scale;   // 2^exposure
uniform int u_tone_curve;            // 0: none (clip), 1: filmic
uniform vec3 u_background_light;  // the panel's background colour, decoded to light
uniform int u_backdrop_mode;         // 0: the colour; 1, 2: the environment, sharp or blurred
uniform mat4 u_inv_view_proj;     // the camera's clip space to the world
uniform sampler2D u_backdrop_map; // the environment's panorama (environment.glsl's u_env_map)
uniform float u_backdrop_rotation;   // degrees about +y
uniform float u_backdrop_intensity;
uniform float u_backdrop_lod;     // the mip level shown (blurred: coarser)

vec3 grade_srgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    vec3 lo = c * 12.92;
    vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(hi, lo, vec3(lessThanEqual(c, vec3(0.0031308))));
}

vec3 grade_tonemap(vec3 x) {
    x = max(x, vec3(0.0));
    if (u_tone_curve == 0) return min(x, vec3(1.0));
    vec3 s = 0.6 * x;
    return clamp(s * (2.51 * s + 0.03) / (s * (2.43 * s + 0.59) + 0.14), 0.0, 1.0);
}

// What is behind the model at the frame's point `uv` (0..1), as light after the curve.
vec3 grade_backdrop(vec2 uv) {
#if !defined(FURLAB_BACKDROP) || !FURLAB_BACKDROP
    return u_background_light;  // a program of its own for the panorama (program_table.hpp says why)
#else
    if (u_backdrop_mode == 0) return u_background_light;
    vec4 near = u_inv_view_proj * vec4(uv * 2.0 - 1.0, -1.0, 1.0);
    vec4 far = u_inv_view_proj * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
    vec3 d = normalize(far.xyz / far.w - near.xyz / near.w);
    // As environment.glsl turns and maps it.
    float r = radians(u_backdrop_rotation), c = cos(r), s = sin(r);
    d = vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
    vec2 st = vec2(atan(d.x, -d.z) / 6.2831853 + 0.5, acos(clamp(d.y, -1.0, 1.0)) / 3.1415927);
    vec3 light = textureLod(u_backdrop_map, st, u_backdrop_lod).rgb * u_backdrop_intensity;
    return grade_tonemap(light * u_exposure_scale);
#endif
}

// The pixel shown at the frame's point `uv` for the scene's `c` (premultiplied,
// coverage in alpha).
vec3 graded(vec4 c, vec2 uv) {
    if (u_grade == 0) return c.rgb;
    float a = clamp(c.a, 0.0, 1.0);
    vec3 fur = a < 1.0 / 4096.0 ? vec3(0.0) : grade_tonemap(c.rgb / a * u_exposure_scale);
    return grade_srgb(mix(grade_backdrop(uv), fur, a));
}

#endif
