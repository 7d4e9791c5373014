// noise.glsl: tileable 2D Perlin noise in the shader (`noise_in_shader`), the same
// hash, gradients and octaves as renderer/noise.cpp, so switching modes keeps the
// pattern. Included by fur.glsl.

uint noise_hash(uint x) {
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

vec2 noise_gradient(ivec2 cell, int cells, uint seed, uint channel) {
    ivec2 c = ivec2(mod(vec2(cell), float(cells)));
    uint h = noise_hash(uint(c.x) + noise_hash(uint(c.y) + noise_hash(seed * 4u + channel)));
    const vec2 dirs[8] = vec2[8](vec2(1, 0), vec2(-1, 0), vec2(0, 1), vec2(0, -1),
                                 vec2(0.70710678, 0.70710678), vec2(-0.70710678, 0.70710678),
                                 vec2(0.70710678, -0.70710678), vec2(-0.70710678, -0.70710678));
    return dirs[h & 7u];
}

float perlin(vec2 p, int cells, uint seed, uint channel) {
    ivec2 i = ivec2(floor(p));
    vec2 t = p - vec2(i);
    float n00 = dot(noise_gradient(i, cells, seed, channel), t);
    float n10 = dot(noise_gradient(i + ivec2(1, 0), cells, seed, channel), t - vec2(1, 0));
    float n01 = dot(noise_gradient(i + ivec2(0, 1), cells, seed, channel), t - vec2(0, 1));
    float n11 = dot(noise_gradient(i + ivec2(1, 1), cells, seed, channel), t - vec2(1, 1));
    vec2 w = t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
    return 1.41421356 * mix(mix(n00, n10, w.x), mix(n01, n11, w.x), w.y);
}

// The three channels at texture coordinate uv (one tile per unit), two octaves each.
vec3 noise_fbm(vec2 uv, int cells, uint seed) {
    vec3 n;
    for (uint c = 0u; c < 3u; ++c) {
        n[c] = 0.8 * perlin(uv * float(cells), cells, seed, c) +
               0.4 * perlin(uv * float(2 * cells), 2 * cells, seed, c + 3u);
    }
    return n;
}
