// noise.hpp: tileable 2D Perlin noise on the CPU, the seed's precomputed noise
// texture. Three independent channels: two displace the fur function's texture
// coordinates, the third is a "potential" whose slope varies the strand frequency
// (see shaders/fur.glsl). Deterministic for a seed; the same integer hash and lattice
// are used by the in-shader version, so both modes give the same pattern. No GL here.
#pragma once

#include <cstdint>
#include <vector>

namespace furlab {

struct NoiseImage {
    int size = 0;             // texels per side
    int cells = 0;            // lattice cells per side (the pattern tiles every `cells`)
    std::vector<float> rgb;   // size*size*3, row-major, each channel in about [-1, 1]
};

// The texture side the seed's rule gives for a fur frequency: larger for higher
// frequencies (about two texels per strand period), a power of two in 16..2048.
int auto_noise_size(float frequency);

// Lattice cells for a texture side: 16 texels a cell keeps bilinear filtering smooth
// and a cell about two to three strands wide at any frequency.
int noise_cells(int size);

// Gradient noise at lattice coordinates (x, y) in [0, cells), tiling with period
// `cells`, for one channel of a seed. Exposed for tests and the benchmark.
float perlin(float x, float y, int cells, uint32_t seed, uint32_t channel);

// Generates the three channels, each two octaves (cells and 2*cells).
NoiseImage make_noise(int size, uint32_t seed);

}  // namespace furlab
