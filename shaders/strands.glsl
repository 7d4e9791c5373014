// strands.glsl: the `strands` pattern, the one copy of its formulas (included by
// fur.glsl; the shells and fins call it). Each cell of a jittered grid in texture
// space holds one round strand; a fragment of the layer at height h (0 root, 1 tip)
// is inside a strand when the strand reaches h and the fragment lies within its
// radius of the strand's centre at h, which curl and clumping move off the root.
// Not here: where the coordinates come from (the noise distortion, fur.glsl), the
// bending (wind.glsl), the lighting (lighting.glsl), the per-frame numbers
// (params/strand_grid.cpp) and the sub-pixel tables (renderer/coverage.cpp).
// Lengths and radii are in grid cells.
#ifndef FURLAB_STRANDS_GLSL
#define FURLAB_STRANDS_GLSL

#include "layers.glsl"

// The strand settings and the grid (u_strand_cells, u_strand_reach) are in
// blocks.glsl (through layers.glsl).
// u_noise_seed (fur.glsl, which includes this file after it) seeds the strands too.

struct StrandSample {
    float margin;     // radius minus distance to the nearest strand's centre (< 0: outside)
    float radius;     // that strand's radius at this height (0: no strand reaches it)
    vec2 lean;        // (centre - fragment) / radius: the normal leans away from the centre
    uint bits;        // that strand's hash (strand_hash): its colour and density numbers derive from it
    float footprint;  // cells per pixel (0 without anti-aliasing)
    vec2 slope;       // d centre / d h in cells: the curl's lean of the strand's tangent (Kajiya-Kay)
};

// One 32-bit hash per strand (and one per clump): the cell and a key multiplied by
// large odd constants, then Wellons' lowbias32 finalizer (two multiplies, three
// xor-shifts). Why not pcg3d's three words: llvmpipe runs every integer op for every
// fragment of every cell searched, and a strand needs only 32 bits (8 each for the
// root's two jitters, its length and its curl's start; the colour and the density's
// numbers are mixed from them once per fragment, strand_tint, shell.frag).
uint strand_hash(uvec2 cell, uint key) {
    uint v = (cell.x * 0x8da6b343u) ^ (cell.y * 0xd8163841u) ^ key;
    v ^= v >> 16u;
    v *= 0x7feb352du;
    v ^= v >> 15u;
    v *= 0x846ca68bu;
    v ^= v >> 16u;
    return v;
}

float strand_unit8(uint bits, uint shift) {
    return float((bits >> shift) & 0xffu) * (1.0 / 255.0);
}

// The strand of grid cell `cell` (s index already wrapped into 0..cells_s-1; `shift`
// adds back the whole turns of s the fragment is away from it), at height h, with the
// curl's rotation `turn` = (cos, sin) of 2 pi curl h and its radius at h, `curl`,
// computed once per fragment. `slope`: the centre's derivative in h (the tangent's
// part along the surface, which only Kajiya-Kay lighting reads; compiled out otherwise).
// Returns radius (0 when the strand ends below h, or when its root is further than
// `near` from the fragment's point p: then its disc cannot reach p, and neither its
// curl nor its clump is computed) and centre.
float strand_at(ivec2 cell, float shift, float h, vec2 turn, float curl, vec2 p, float near, out vec2 centre,
                out uint bits, out vec2 slope) {
    slope = vec2(0.0);
    uint r = strand_hash(uvec2(cell), uint(u_noise_seed));
    bits = r;
    // The root: the cell's centre, moved by up to half a cell times the jitter.
    vec2 jitter = vec2(strand_unit8(r, 0u), strand_unit8(r, 8u)) - 0.5;
    vec2 root = vec2(cell) + vec2(shift, 0.0) + 0.5 + u_strand_jitter * jitter;
    // Present up to its own length (1 - v * random) of the height a curled strand may
    // reach; the radius tapers over that length.
    float top = (1.0 - u_length_variation * strand_unit8(r, 16u)) * u_strand_reach;
    vec2 to_root = root - p;
    if (h > top || dot(to_root, to_root) > near * near) return 0.0;
    float radius = u_thickness * (1.0 - u_taper * h / top);
    // Curl: round the root axis, the radius ramping up from the root as h (2 - h)
    // (and with the turns while under one: no curl, a straight strand), starting at a
    // random angle (a rational point on the unit circle: no trig).
    centre = root;
    if (curl > 0.0) {
        float u = strand_unit8(r, 24u) * 2.0 - 1.0;
        vec2 start = vec2(1.0 - u * u, 2.0 * u) / (1.0 + u * u);
        vec2 around = vec2(turn.x * start.x - turn.y * start.y, turn.y * start.x + turn.x * start.y);
        centre += curl * around;
        // The ramp's derivative, then the turn's.
        slope = u_curl_radius * min(u_curl, 1.0) * (2.0 - 2.0 * h) * around +
                curl * 2.0 * kPi * u_curl * vec2(-around.y, around.x);
    }
    // Clumping: towards the jittered centre of the clump the cell belongs to, by up to
    // 0.4 cells at the tips, which keeps every strand within the 3x3 search.
    if (u_clumping > 0.0) {
        vec2 clump = floor(vec2(cell) / u_clump_size);
        uint c = strand_hash(uvec2(ivec2(clump) + 4096), uint(u_noise_seed) ^ 0x9e3779b9u);
        vec2 offset = vec2(float(c & 0xffffu), float(c >> 16u)) * (1.0 / 65535.0) - 0.5;
        vec2 to_clump = (clump + 0.5 + 0.6 * offset) * u_clump_size + vec2(shift, 0.0) - root;
        float pull = 0.4 * u_clumping * h;
        centre += to_clump * min(1.0, pull * inversesqrt(max(dot(to_clump, to_clump), 1e-8)));
    }
    return radius;
}

// The strands near texture point `uv` at height h. With FURLAB_STRAND_NEAR4 (set
// on the CPU, params/strand_grid.hpp: no strand's disc reaches a whole cell from its
// cell's centre) the nearest 2x2 cells, those whose centres are within a cell of p
// along each axis: the quadrant of p's cell that p lies in picks them. Otherwise the
// 3x3 around p's cell (root jitter <= 0.5, curl <= 0.25, clump pull <= 0.4 and
// radius <= 0.35 cells keep every strand that can cover the fragment within them).
// Why the choice is made on the CPU, as a compiled-out loop: llvmpipe runs a branch
// or a loop for a whole block of fragments as long as one of them needs it, so a size
// chosen per fragment would cost the larger search; the 2x2 does 4 cells, not 9.
// `footprint`: cells per pixel (strand_footprint; 0 without anti-aliasing).
StrandSample strand_sample(vec2 uv, float h, float footprint) {
    vec2 p = uv * u_strand_cells;
    StrandSample s = StrandSample(-1e9, 0.0, vec2(0.0), 0u, footprint, vec2(0.0));
    // Early-outs (llvmpipe skips a branch that no fragment of its block takes): above
    // every strand's top; and where so many strands share a pixel that strand_alpha
    // shows the mean coverage alone (the tint then averages out to 1 too).
    if (h > u_strand_reach || footprint >= 1.0) return s;
    // How far from p a root can be and its disc still reach p (or its anti-aliased
    // edge, 0.325 footprints wide outside it): the curl's radius, the clump pull and
    // the radius at h (tapered as over the tallest strand: no strand is wider).
    float curl = u_curl_radius * min(u_curl, 1.0) * h * (2.0 - h);
    float near = curl + 0.4 * u_clumping * h +
                 u_thickness * (1.0 - u_taper * h) + 0.325 * footprint;
    int cells_s = int(u_strand_cells.x);
#if FURLAB_STRAND_NEAR4
    const int kCells = 2;
    ivec2 first = ivec2(floor(p - 0.5));
#else
    const int kCells = 3;
    ivec2 first = ivec2(floor(p)) - 1;
#endif
    // s wraps: the first column reduced into 0..cells_s-1 once, through a float floor
    // (exact for these magnitudes), the next ones by a subtraction. Not the integer
    // %: llvmpipe divides integers lane by lane, two per cell were much of its cost.
    int first_wrapped = first.x - cells_s * int(floor(float(first.x) / u_strand_cells.x));
    first_wrapped += first_wrapped < 0 ? cells_s : 0;
    first_wrapped -= first_wrapped >= cells_s ? cells_s : 0;
    // The curl's turn, and no trig without curl (llvmpipe expands sin and cos into
    // long polynomials; a branch on a uniform is skipped whole).
    vec2 turn = vec2(1.0, 0.0);
    if (curl > 0.0) {
        float angle = 2.0 * kPi * u_curl * h;
        turn = vec2(cos(angle), sin(angle));
    }
    for (int j = 0; j < kCells; ++j) {
        for (int i = 0; i < kCells; ++i) {
            int wrapped = first_wrapped + i;
            wrapped -= wrapped >= cells_s ? cells_s : 0;
            vec2 centre, slope;
            uint bits;
            float radius = strand_at(ivec2(wrapped, first.y + j), float(first.x + i - wrapped), h, turn, curl, p, near,
                                     centre, bits, slope);
            if (radius <= 0.0) continue;
            vec2 d = centre - p;
            float margin = radius - length(d);
            // The lean (d / radius) only for the nearest: one division per fragment.
            if (margin > s.margin) s = StrandSample(margin, radius, d, bits, footprint, slope);
        }
    }
    if (s.radius > 0.0) s.lean /= s.radius;
    return s;
}

// Cells per pixel at `uv`: how far the distance to a strand's centre can change
// across the pixel. Outside any branch (screen derivatives).
float strand_footprint(vec2 uv) {
    vec2 p = uv * u_strand_cells;
    return max(length(vec2(dFdx(p.x), dFdy(p.x))), length(vec2(dFdx(p.y), dFdy(p.y))));
}

// Alpha of a strand fragment. Plain: inside or not. Anti-aliased: the disc's edge
// filtered over the pixel: a linear ramp (a box filter of a straight edge) 0.65 of the
// footprint wide, as measured against the supersampled frame (tests/gl/
// antialias_gltest.cpp: ratio 0.59 at one footprint, 0.47 at 0.6 to 0.7, 0.64 at a
// quarter). Narrower than one footprint because the footprint is the larger of the
// two axes' gradient lengths and the ramps of the layers stacked on the same strand
// compound. Measured and rejected: alpha 1 - (1 - c) / (1 - c_above) with c_above the
// same strand's coverage one layer up (exact for nested discs, but parallax and
// bending move the layers apart: ratio 1.2). As strands shrink below a pixel it fades
// to the layer's mean (`subpixel_alpha`, from the CPU tables) from 0.3 to 1 cell a
// pixel (0.2 to 0.6 measured 0.44 at 4x the frequency but 0.50 at the default).
float strand_alpha(StrandSample s, float subpixel_alpha) {
#if FURLAB_ANTIALIAS
    float fade = smoothstep(0.3, 1.0, s.footprint);
    if (s.radius <= 0.0) return subpixel_alpha * fade;
    float alpha = clamp(s.margin / max(0.65 * s.footprint, 1e-4) + 0.5, 0.0, 1.0);
    return mix(alpha, subpixel_alpha, fade);
#else
    return s.margin > 0.0 ? 1.0 : 0.0;
#endif
}

// Whether a density map keeps the strand: when its own random number is under the
// map's value, so white keeps every strand (r < 1), black none, and the shells and
// fins of a strand agree.
bool strand_kept(StrandSample s, float map_density) {
    return float((s.bits * 2654435761u) >> 8u) * (1.0 / 16777216.0) < map_density;
}

// 0 while strands are resolved, 1 when so many share a pixel that their lighting
// must be averaged (lighting.glsl), as fur_subpixel() for the seed.
float strand_subpixel(float footprint) {
    return smoothstep(0.3, 1.0, footprint);
}

// The strand's colour as a multiple of the coat's: value and a hue turn (a shift
// orthogonal to grey), each up to +-color_variation/2.
vec3 strand_tint(StrandSample s) {
    if (s.radius <= 0.0) return vec3(1.0);
    // Numbers of their own, not the root's and length's: the hash mixed once more.
    uint c = s.bits * 0x85ebca6bu;
    c ^= c >> 15u;
    float value = strand_unit8(c, 24u) - 0.5;
    vec2 hue = vec2(strand_unit8(c, 16u), strand_unit8(c, 8u)) - 0.5;
    vec3 turn = hue.x * vec3(0.7071, -0.7071, 0.0) + hue.y * vec3(0.4082, 0.4082, -0.8165);
    return max(vec3(0.0), (1.0 + u_color_variation * value) * (1.0 + u_color_variation * turn));
}

#endif
