// environment.glsl: the light around the model (environment != none, FURLAB_ENV 1):
// its diffuse light from nine spherical-harmonic coefficients (assets/environment.hpp
// folds their constants in), and its radiance from the panorama's mip chain, blurrier
// for a broader highlight. Directions are world space; the panorama turns about +y by
// u_environment_rotation. The vertex stages (displace.glsl) and the march evaluate it
// once a vertex or a ray and hand it to lighting.glsl through fur_env_diffuse and
// fur_env_radiance. Not here: how much of it a coat takes (lighting.glsl).
#ifndef FURLAB_ENVIRONMENT_GLSL
#define FURLAB_ENVIRONMENT_GLSL

#include "blocks.glsl"

#if defined(FURLAB_ENV) && FURLAB_ENV
uniform vec3 u_env_sh[9];
uniform sampler2D u_env_map;  // equirectangular, rows from the zenith down, mipmapped

// The panorama's direction for the world's `d`: turned back by the rotation.
vec3 env_turned(vec3 d) {
    float a = radians(u_environment_rotation);
    float c = cos(a), s = sin(a);
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

// The irradiance over pi for normal `n`: what a white matte surface facing `n` shows.
vec3 env_diffuse(vec3 n) {
    n = env_turned(n);
    vec3 e = u_env_sh[0] + u_env_sh[1] * n.y + u_env_sh[2] * n.z + u_env_sh[3] * n.x +
             u_env_sh[4] * (n.x * n.y) + u_env_sh[5] * (n.y * n.z) + u_env_sh[6] * (3.0 * n.z * n.z - 1.0) +
             u_env_sh[7] * (n.x * n.z) + u_env_sh[8] * (n.x * n.x - n.y * n.y);
    return max(e, vec3(0.0)) * u_environment_intensity;
}

// The light arriving from `d`, blurred over a lobe of `exponent` (Phong's: about
// sqrt(2 / exponent) radians wide): the mip level whose texels are that wide.
vec3 env_radiance(vec3 d, float exponent) {
    d = env_turned(normalize(d));
    vec2 uv = vec2(atan(d.x, -d.z) / 6.2831853 + 0.5, acos(clamp(d.y, -1.0, 1.0)) / 3.1415927);
    float texel = 6.2831853 / float(textureSize(u_env_map, 0).x);
    float lod = clamp(log2(sqrt(2.0 / max(exponent, 1.0)) / texel), 0.0, 7.0);
    return textureLod(u_env_map, uv, lod).rgb * u_environment_intensity;
}

// The direction a strand or a surface mirrors the eye's `v` (towards the eye) into,
// around `shade` (the strand's direction for Kajiya-Kay, its normal for Blinn-Phong):
// where the environment's highlight comes from.
vec3 env_mirror(vec3 shade, vec3 v) {
#if defined(FURLAB_LIGHTING) && FURLAB_LIGHTING
    return v - 2.0 * dot(shade, v) * shade;  // the cone of a cylinder: T.L = -T.V
#else
    return 2.0 * dot(shade, v) * shade - v;
#endif
}

// The exponent of the coat's highlight lobe, which sets the blur.
float env_exponent() {
#if defined(FURLAB_LIGHTING) && FURLAB_LIGHTING
    return u_primary_gloss;
#else
    return u_shininess;
#endif
}
#endif

#endif
