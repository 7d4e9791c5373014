// teapot_uv.cpp: the texture coordinates of the teapot's three kinds of patch group
// (teapot.cpp's opening says what each map is for): a surface of revolution (rim,
// body, bottom), a disc (lid and knob) and two tubes (handle, spout). Only the
// coordinates: positions, normals and tangents are made elsewhere.
#include "geometry/teapot_parts.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace furlab::teapot_parts {

// Rim, body and bottom: s = angle round the axis / 2 pi, t = arc length down the
// profile / pi. Each patch's angles are unwrapped about its own centre, so s is
// continuous inside a patch and jumps by exactly 1 between the patches either side of
// the wrap, which the fur function's rounded s frequency does not see.
void parametrise_pot(Grid& g, const std::array<ControlPoints, 32>& cps) {
    const int n = g.n;
    const float two_pi = 2.0f * std::numbers::pi_v<float>, pi = std::numbers::pi_v<float>;
    ProfileSteps steps = profile_steps(g, kPot);
    float arc = 0;
    for (size_t r = 0; r < kPot.size(); ++r) {
        const Ring& ring = kPot[r];
        std::array<float, 4> centre;
        for (int k = 0; k < 4; ++k) {
            glm::vec2 c = around_axis(eval(cps[static_cast<size_t>(ring.first + k)], 0.5f, 0.5f).p);
            centre[static_cast<size_t>(k)] = std::atan2(c.y, c.x);
        }
        for (int q = 0; q <= n; ++q) {
            int i = ring.reversed ? n - q : q;
            for (int k = 0; k < 4; ++k) {
                int patch = ring.first + k;
                for (int j = 0; j <= n; ++j) {
                    glm::vec2 d = around_axis(g.at(patch, i, j));
                    // On the axis (the base centre) the angle is the column's, taken
                    // from the next row out: the triangles there keep their shape.
                    if (glm::length(d) < 1e-4f) d = around_axis(g.at(patch, i == 0 ? 1 : n - 1, j));
                    float angle = std::atan2(d.y, d.x);
                    angle -= two_pi * std::round((angle - centre[static_cast<size_t>(k)]) / two_pi);
                    g.uv_at(patch, i, j) = glm::vec2(angle / two_pi, arc / pi);
                }
            }
            if (q < n) arc += steps.length[r * static_cast<size_t>(n) + static_cast<size_t>(q)];
        }
    }
}

// Knob and lid: a polar map from the knob's top, the angle round the axis and a
// radius rho grown down the profile. A disc needs no s that goes round, so this map
// has no wrap and no seam anywhere, and no point where strands converge: the top of
// the knob is as even as the lid. Where the profile runs level, rho grows like the
// true radius and the map is exact; the knob's neck, narrower than the bulb above
// it, cannot be: there strands round are (rho / radius) times finer. Each step down
// the profile, rho grows by radius / rho per unit of length (equal-area: along and
// round then share the distortion, which lets the lid beyond the neck come back to
// the exact map), but never so little that one direction is more than
// kMaxAnisotropy times the other: the texture's s and t directions would meet at
// too slant an angle for a tangent frame.
constexpr float kMaxAnisotropy = 6.0f;
void parametrise_lid(Grid& g) {
    const int n = g.n;
    const float two_pi = 2.0f * std::numbers::pi_v<float>, pi = std::numbers::pi_v<float>;
    ProfileSteps steps = profile_steps(g, kLid);
    float rho = 0;
    for (size_t r = 0; r < kLid.size(); ++r) {
        const Ring& ring = kLid[r];
        for (int q = 0; q <= n; ++q) {
            int i = ring.reversed ? n - q : q;
            for (int k = 0; k < 4; ++k)
                for (int j = 0; j <= n; ++j) {
                    glm::vec2 d = around_axis(g.at(ring.first + k, i, j));
                    float len = glm::length(d);
                    glm::vec2 xz = len > 1e-6f ? d * (rho / len) : glm::vec2(0);
                    g.uv_at(ring.first + k, i, j) = glm::vec2(xz.x / two_pi, xz.y / pi);
                }
            if (q == n) continue;
            const size_t step = r * static_cast<size_t>(n) + static_cast<size_t>(q);
            const float dl = steps.length[step];
            // The strip's mean radius, from its area; `ratio` is rho / radius half
            // way down the step (1 at the top, where both start from zero).
            const float radius = steps.area[step] / (two_pi * dl);
            const float ratio = rho > 0 ? (rho + 0.5f * dl) / radius : 1.0f;
            rho += dl * std::max(1.0f / ratio, ratio / kMaxAnisotropy);
        }
    }
}

// Handle and spout: t is the arc length along the tube / pi (the mean over the
// cross-section, so t is constant round it), and s goes once round the tube, 0 to 1
// from half a's v = 0 (period 1, so seamless). Once round is as little as s can go
// without a seam, and it is still 4 to 12 times the strands that the tube's
// circumference (0.5 to 1.4 model units against the body's 2 pi) holds at the
// body's size. So s runs at the body's rate (1/(2 pi) per model unit) over most of
// the way round and makes up the rest of the turn in a narrow band along the mirror
// line least seen (`band_at`: 0 for half a's v = 0, 1/2 for its v = 1), where the
// strands are far below a pixel and show their mean coverage.
constexpr float kBandHalfWidth = 0.1f;  // of the way round, either side of the line
// How fast the spacing round the tube may follow its circumference along it, per
// unit of length: a tube that narrows quickly (the spout's flared lip) would
// otherwise fan the strands out so far that s and t meet at a slant.
constexpr float kFollow = 1.0f;
void parametrise_tube(Grid& g, std::span<const Segment> segments, float band_at) {
    const int n = g.n;
    const float pi = std::numbers::pi_v<float>, body_rate = 1.0f / (2.0f * pi);
    const size_t loop_points = static_cast<size_t>(2 * n + 1);
    // Every cross-section along the tube as one loop (half a's columns 0..n, then
    // b's 1..n), with the arc length round it and the mean distance to the next one
    // (zero from a segment's last row to the next segment's first, the same row).
    struct Row {
        const Segment* seg;
        int i;
        std::vector<float> around;
        float step;
    };
    std::vector<Row> rows;
    for (const Segment& seg : segments)
        for (int i = 0; i <= n; ++i) {
            Row r{&seg, i, std::vector<float>(loop_points, 0.0f), 0.0f};
            auto point = [&](int k) { return k <= n ? g.at(seg.a, i, k) : g.at(seg.b, i, k - n); };
            for (int k = 1; k <= 2 * n; ++k)
                r.around[static_cast<size_t>(k)] = r.around[static_cast<size_t>(k - 1)] + glm::length(point(k) - point(k - 1));
            if (i < n) {
                double step = 0;
                for (int patch : {seg.a, seg.b})
                    for (int j = 0; j <= n; ++j) step += glm::length(g.at(patch, i + 1, j) - g.at(patch, i, j));
                r.step = static_cast<float>(step / (2 * (n + 1)));
            }
            rows.push_back(std::move(r));
        }
    // Per edge of the loop, how much of the band it is in, by its place in the
    // patches' v (the same for every row).
    std::vector<float> weight(static_cast<size_t>(2 * n));
    float band_weight = 0;
    for (int k = 0; k < 2 * n; ++k) {
        float d = std::abs((k + 0.5f) / (2 * n) - band_at);
        d = std::min(d, 1.0f - d);
        float c = d < kBandHalfWidth ? std::cos(0.5f * pi * d / kBandHalfWidth) : 0.0f;
        weight[static_cast<size_t>(k)] = c * c;
        band_weight += c * c;
    }
    if (band_weight <= 0) {  // too coarse a tessellation for the band: spread it round
        std::fill(weight.begin(), weight.end(), 1.0f);
        band_weight = static_cast<float>(2 * n);
    }
    float arc = 0, followed = rows.front().around.back(), from_previous = 0;
    for (const Row& r : rows) {
        const float loop = r.around.back();
        // The circumference the spacing round follows, changing by at most kFollow
        // per unit of length along the tube.
        followed += std::clamp(loop - followed, -kFollow * from_previous, kFollow * from_previous);
        // s per edge: the body's rate over the followed circumference, plus the
        // band's share of what is left of one whole turn (none for a tube as wide
        // as the body, which is then stretched to one turn).
        const float extra = std::max(0.0f, 1.0f - body_rate * followed) / band_weight;
        std::vector<float> s(loop_points, 0.0f);
        for (int k = 0; k < 2 * n; ++k)
            s[static_cast<size_t>(k + 1)] = s[static_cast<size_t>(k)] +
                body_rate * followed * (r.around[static_cast<size_t>(k + 1)] - r.around[static_cast<size_t>(k)]) / loop +
                extra * weight[static_cast<size_t>(k)];
        // Normalised, so the loop closes at exactly s = 1 whatever the rounding.
        for (int k = 0; k <= 2 * n; ++k) {
            glm::vec2 uv(s[static_cast<size_t>(k)] / s.back(), arc / pi);
            if (k <= n) g.uv_at(r.seg->a, r.i, k) = uv;
            if (k >= n) g.uv_at(r.seg->b, r.i, k - n) = uv;
        }
        arc += r.step;
        from_previous = r.step;
    }
}

}  // namespace furlab::teapot_parts
