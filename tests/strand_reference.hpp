// strand_reference.hpp: the strands pattern (shaders/strands.glsl) written again on
// the CPU, as the reference the shader is compared against pixel by pixel, and the
// strand's path through the coat, for checking that no strand ends past `length`.
// Written out again rather than shared, so a change to either side shows. Not the
// anti-aliasing or the lighting: the plain inside-or-outside of a strand only.
#pragma once

#include "params/fur_params.hpp"
#include "params/strand_grid.hpp"

#include <glm/vec2.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace furlab::test {

// strands.glsl's strand_hash: the cell and a key by odd constants, lowbias32's finalizer.
inline uint32_t strand_hash(uint32_t x, uint32_t y, uint32_t key) {
    uint32_t v = (x * 0x8da6b343u) ^ (y * 0xd8163841u) ^ key;
    v ^= v >> 16u;
    v *= 0x7feb352du;
    v ^= v >> 15u;
    v *= 0x846ca68bu;
    v ^= v >> 16u;
    return v;
}

inline float unit8(uint32_t bits, uint32_t shift) { return static_cast<float>((bits >> shift) & 0xffu) / 255.0f; }

// One strand: its root (cell units), its top (height fraction it reaches) and its
// centre at height h.
struct RefStrand {
    glm::vec2 root{0.0f};
    float top = 0.0f;
    glm::vec2 start{1.0f, 0.0f};  // the curl's starting direction
    glm::vec2 to_clump{0.0f};
};

inline RefStrand ref_strand(const Look& p, int cx, int cy, float shift) {
    const float reach = strand_grid(p).reach;
    uint32_t r = strand_hash(static_cast<uint32_t>(cx), static_cast<uint32_t>(cy), static_cast<uint32_t>(p.view.noise_seed));
    RefStrand s;
    glm::vec2 jitter(unit8(r, 0u) - 0.5f, unit8(r, 8u) - 0.5f);
    s.root = glm::vec2(static_cast<float>(cx) + shift + 0.5f, static_cast<float>(cy) + 0.5f) + p.coats[0].strand_jitter * jitter;
    s.top = (1.0f - p.coats[0].length_variation * unit8(r, 16u)) * reach;
    float u = unit8(r, 24u) * 2.0f - 1.0f;
    s.start = glm::vec2(1.0f - u * u, 2.0f * u) / (1.0f + u * u);
    if (p.coats[0].clumping > 0.0f) {
        glm::vec2 clump(std::floor(static_cast<float>(cx) / p.coats[0].clump_size), std::floor(static_cast<float>(cy) / p.coats[0].clump_size));
        uint32_t c = strand_hash(static_cast<uint32_t>(static_cast<int>(clump.x) + 4096),
                                 static_cast<uint32_t>(static_cast<int>(clump.y) + 4096),
                                 static_cast<uint32_t>(p.view.noise_seed) ^ 0x9e3779b9u);
        glm::vec2 offset(static_cast<float>(c & 0xffffu) / 65535.0f - 0.5f, static_cast<float>(c >> 16u) / 65535.0f - 0.5f);
        s.to_clump = (clump + 0.5f + 0.6f * offset) * p.coats[0].clump_size + glm::vec2(shift, 0.0f) - s.root;
    }
    return s;
}

// The centre's offset from the root at height h (curl and clump pull), kept apart
// from the root so that a path integrated in small steps keeps its precision.
inline glm::vec2 ref_offset(const Look& p, const RefStrand& s, float h) {
    float angle = 2.0f * 3.14159265f * p.coats[0].curl * h;
    glm::vec2 turn(std::cos(angle), std::sin(angle));
    glm::vec2 around(turn.x * s.start.x - turn.y * s.start.y, turn.y * s.start.x + turn.x * s.start.y);
    glm::vec2 c = p.coats[0].curl_radius * std::min(p.coats[0].curl, 1.0f) * h * (2.0f - h) * around;
    float d = glm::length(s.to_clump);
    if (p.coats[0].clumping > 0.0f && d > 0.0f) c += s.to_clump * std::min(1.0f, 0.4f * p.coats[0].clumping * h / d);
    return c;
}

inline glm::vec2 ref_centre(const Look& p, const RefStrand& s, float h) { return s.root + ref_offset(p, s, h); }

// The strand's radius at h, 0 when it ends below h.
inline float ref_radius(const Look& p, const RefStrand& s, float h) {
    if (h > s.top) return 0.0f;
    return p.coats[0].thickness * (1.0f - p.coats[0].taper * h / s.top);
}

// Radius minus distance to the nearest strand's centre at texture point (s, t) and
// height h, over every cell within two of it (the shader searches one).
inline float ref_margin(const Look& p, float s, float t, float h) {
    StrandGrid g = strand_grid(p);
    glm::vec2 q(s * g.cells_s, t * g.cells_t);
    int bx = static_cast<int>(std::floor(q.x)), by = static_cast<int>(std::floor(q.y));
    int ns = static_cast<int>(g.cells_s);
    float best = -1e9f;
    for (int j = -2; j <= 2; ++j)
        for (int i = -2; i <= 2; ++i) {
            int cx = bx + i, w = ((cx % ns) + ns) % ns;
            RefStrand st = ref_strand(p, w, by + j, static_cast<float>(cx - w));
            float r = ref_radius(p, st, h);
            if (r <= 0.0f) continue;
            best = std::max(best, r - glm::length(ref_centre(p, st, h) - q));
        }
    return best;
}

}  // namespace furlab::test
