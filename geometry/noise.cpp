// noise.cpp: tileable Perlin noise (see header). Written for speed because it is
// regenerated whenever the artist drags the frequency: gradients are looked up once
// per lattice cell and the inner loop is plain arithmetic along a row.
#include "geometry/noise.hpp"

#include <algorithm>
#include <cmath>

namespace furlab {
namespace {

// A 32-bit integer hash (the "lowbias32" mix); shaders/noise.glsl has the same one.
inline uint32_t hash(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

inline uint32_t lattice_hash(int ix, int iy, uint32_t seed, uint32_t channel) {
    return hash(static_cast<uint32_t>(ix) + hash(static_cast<uint32_t>(iy) + hash(seed * 4u + channel)));
}

// One of 8 unit gradient directions, chosen by the hash (as Perlin's improved noise).
inline void gradient(uint32_t h, float& gx, float& gy) {
    static const float kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                      {0.70710678f, 0.70710678f}, {-0.70710678f, 0.70710678f},
                                      {0.70710678f, -0.70710678f}, {-0.70710678f, -0.70710678f}};
    gx = kDirs[h & 7u][0];
    gy = kDirs[h & 7u][1];
}

inline float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

inline int wrap(int i, int n) {
    int r = i % n;
    return r < 0 ? r + n : r;
}

// Adds `weight` * one octave of `cells` lattice cells to `out` (size*size, stride 3).
// `size` is a multiple of `cells`, so every cell holds the same texel offsets: their
// fade weights are computed once, and each cell's gradients are read once per row.
void add_octave(float* out, int size, int cells, uint32_t seed, uint32_t channel, float weight) {
    const int per_cell = size / cells;
    std::vector<float> t(static_cast<size_t>(per_cell)), w(static_cast<size_t>(per_cell));
    for (int k = 0; k < per_cell; ++k) {
        t[k] = (static_cast<float>(k) + 0.5f) / static_cast<float>(per_cell);
        w[k] = fade(t[k]);
    }
    std::vector<float> g0x(static_cast<size_t>(cells)), g0y(g0x.size()), g1x(g0x.size()), g1y(g0x.size());
    std::vector<float> row(static_cast<size_t>(size));
    const float scale = weight * 1.41421356f;  // one octave then spans about [-1, 1]
    for (int iy = 0; iy < cells; ++iy) {
        // The gradients of the lattice rows below and above this band of texel rows.
        for (int ix = 0; ix < cells; ++ix) {
            gradient(lattice_hash(ix, iy, seed, channel), g0x[ix], g0y[ix]);
            gradient(lattice_hash(ix, iy + 1 == cells ? 0 : iy + 1, seed, channel), g1x[ix], g1y[ix]);
        }
        for (int ky = 0; ky < per_cell; ++ky) {
            const float ty = t[ky], wy = w[ky];
            for (int ix = 0; ix < cells; ++ix) {
                const int jx = ix + 1 == cells ? 0 : ix + 1;
                // Each corner's contribution is linear in tx: c + d * tx.
                const float c00 = g0y[ix] * ty, d00 = g0x[ix];
                const float c10 = -g0x[jx] + g0y[jx] * ty, d10 = g0x[jx];
                const float c01 = g1y[ix] * (ty - 1), d01 = g1x[ix];
                const float c11 = -g1x[jx] + g1y[jx] * (ty - 1), d11 = g1x[jx];
                float* r = row.data() + ix * per_cell;
                for (int kx = 0; kx < per_cell; ++kx) {
                    const float tx = t[kx], wx = w[kx];
                    const float n00 = c00 + d00 * tx, n10 = c10 + d10 * tx;
                    const float n01 = c01 + d01 * tx, n11 = c11 + d11 * tx;
                    const float a = n00 + wx * (n10 - n00);
                    const float b = n01 + wx * (n11 - n01);
                    r[kx] = a + wy * (b - a);
                }
            }
            float* dst = out + (static_cast<size_t>(iy) * per_cell + ky) * size * 3;
            for (int x = 0; x < size; ++x) dst[3 * x] += scale * row[x];
        }
    }
}

}  // namespace

int auto_noise_size(float frequency) {
    int size = 16;
    while (size < 2.0f * frequency && size < 2048) size *= 2;
    return size;
}

int noise_cells(int size) { return std::max(1, size / 16); }

float perlin(float x, float y, int cells, uint32_t seed, uint32_t channel) {
    int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
    float tx = x - static_cast<float>(ix), ty = y - static_cast<float>(iy);
    float g[4][2];
    gradient(lattice_hash(wrap(ix, cells), wrap(iy, cells), seed, channel), g[0][0], g[0][1]);
    gradient(lattice_hash(wrap(ix + 1, cells), wrap(iy, cells), seed, channel), g[1][0], g[1][1]);
    gradient(lattice_hash(wrap(ix, cells), wrap(iy + 1, cells), seed, channel), g[2][0], g[2][1]);
    gradient(lattice_hash(wrap(ix + 1, cells), wrap(iy + 1, cells), seed, channel), g[3][0], g[3][1]);
    float n00 = g[0][0] * tx + g[0][1] * ty, n10 = g[1][0] * (tx - 1) + g[1][1] * ty;
    float n01 = g[2][0] * tx + g[2][1] * (ty - 1), n11 = g[3][0] * (tx - 1) + g[3][1] * (ty - 1);
    float wx = fade(tx), wy = fade(ty);
    float a = n00 + wx * (n10 - n00), b = n01 + wx * (n11 - n01);
    return 1.41421356f * (a + wy * (b - a));
}

NoiseImage make_noise(int size, uint32_t seed) {
    NoiseImage img;
    img.size = std::clamp(size, 16, 2048);
    img.cells = noise_cells(img.size);
    img.rgb.assign(static_cast<size_t>(img.size) * img.size * 3, 0.0f);
    for (uint32_t c = 0; c < 3; ++c) {
        // Two octaves: the lattice, and half its cell size at half the weight.
        add_octave(img.rgb.data() + c, img.size, img.cells, seed, c, 0.8f);
        add_octave(img.rgb.data() + c, img.size, img.cells * 2, seed, c + 3, 0.4f);
    }
    return img;
}

}  // namespace furlab
