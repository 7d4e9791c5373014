// teapot.cpp: tessellates Newell's 32 Bezier patches into a Mesh. Three things make
// the result fit for fur: outward normals that are never NaN (the lid top and the base
// centre are patch rows collapsed to one point, where the patch derivative vanishes),
// smooth normals across patch seams (welded by position), and texture coordinates that
// run on from patch to patch at the sphere's rate (1/(2 pi) of s and 1/pi of t per
// model unit), so no patch border shows and strands have the body's size wherever the
// shape allows. Patches are grouped by what they form (read off the data: see kPot,
// kLid, kHandle, kSpout) and each group gets one parametrisation:
// - rim, body and bottom, one surface of revolution about the teapot's axis: s is
//   the angle round the axis / 2 pi (period 1, which the fur function's rounded s
//   frequency makes seamless), t the arc length down the profile from the rim's inner
//   edge to the base centre. The base converges to its centre like the sphere's pole:
//   joined smoothly to the body, its s must go once round too.
// - lid and knob, a disc with a free edge: a polar map from the top of the knob (no s
//   that goes round, so no wrap and no convergence), equal-area where that keeps the
//   two directions within kMaxAnisotropy of each other.
// - handle and spout, tubes of two mirrored halves: s goes once round the tube (period
//   1) at the body's rate over most of the way and makes up the rest of the turn in a
//   narrow band along the line least seen; t is the arc length along the tube.
// The tangent frame follows the texture: d position / d s per triangle, summed at
// each vertex and across smooth seams.
#include "renderer/mesh.hpp"
#include "renderer/teapot_data.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <utility>

namespace furlab {
namespace {

// Newell's frame is z up and about 6.5 wide; ours is y up with the model centred,
// scaled so the body's radius is 1 like the sphere's: the same fur length and
// frequency then give the same strands on both.
constexpr float kScale = 0.5f;
glm::vec3 to_model(const std::array<float, 3>& p) {
    // (x, y, z) -> (x, z, -y) is a rotation, so the patch orientation is kept.
    return glm::vec3(p[0] - 0.2625f, p[2] - 1.575f, -p[1]) * kScale;
}
// Newell's z axis (x = y = 0), round which rim, body, bottom, lid and knob turn.
constexpr float kAxisX = -0.2625f * kScale;

// The groups, found from the data (corners and centres of every patch in the model
// frame): each patch's u runs along the profile (or the tube) and v round the axis
// (or half round the tube).
// A ring is four patches round the axis, first..first+3, with u running along the
// group's profile or against it (`reversed`).
struct Ring {
    int first;
    bool reversed;
};
// Rim (inner lip edge up over the lip to the outer edge), upper body, lower body,
// then the bottom, whose u runs from the base centre (collapsed row) out to the edge.
constexpr std::array<Ring, 4> kPot = {{{0, false}, {4, false}, {8, false}, {28, true}}};
// Knob (u from the top, a collapsed row, down to the neck), then the lid out to its
// edge, which is free: the lid rests in the opening without touching the rim.
constexpr std::array<Ring, 2> kLid = {{{20, false}, {24, false}}};
// A tube segment: two mirrored halves whose v runs round one half each, `a` from
// one mirror line (z = 0) to the other over z > 0 and `b` back over z < 0; u runs
// along the tube, and a segment's last row is the next one's first.
struct Segment {
    int a, b;
};
// Handle from its upper end on the body to its lower end on the body (both ends are
// creases: the handle enters the body there); spout from the body out to the open tip.
constexpr std::array<Segment, 2> kHandle = {{{12, 13}, {14, 15}}};
constexpr std::array<Segment, 2> kSpout = {{{16, 17}, {18, 19}}};

void bernstein(float t, float b[4], float d[4]) {
    float s = 1.0f - t;
    b[0] = s * s * s;
    b[1] = 3 * t * s * s;
    b[2] = 3 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3 * s * s;
    d[1] = 3 * s * s - 6 * t * s;
    d[2] = 6 * t * s - 3 * t * t;
    d[3] = 3 * t * t;
}

struct PatchSample {
    glm::vec3 p, du, dv;
};

PatchSample eval(const std::array<glm::vec3, 16>& cp, float u, float v) {
    float bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    PatchSample s{glm::vec3(0), glm::vec3(0), glm::vec3(0)};
    // Row index i follows u, column index j follows v.
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const glm::vec3& c = cp[static_cast<size_t>(i * 4 + j)];
            s.p += c * bu[i] * bv[j];
            s.du += c * du[i] * bv[j];
            s.dv += c * bu[i] * dv[j];
        }
    return s;
}

// Derivatives at (u, v), taken a little inside the patch where one of them vanishes
// (a row collapsed to a point): the limit direction is what the surface has there.
PatchSample eval_nondegenerate(const std::array<glm::vec3, 16>& cp, float u, float v) {
    PatchSample s = eval(cp, u, v);
    const float eps = 1e-3f;
    float nu = u < 0.5f ? u + eps : u - eps;
    float nv = v < 0.5f ? v + eps : v - eps;
    if (glm::length(s.du) < 1e-5f) s.du = eval(cp, u, nv).du;
    if (glm::length(s.dv) < 1e-5f) s.dv = eval(cp, nu, v).dv;
    if (glm::length(glm::cross(s.du, s.dv)) < 1e-9f) {
        PatchSample in = eval(cp, nu, nv);
        s.du = in.du;
        s.dv = in.dv;
    }
    return s;
}

// The tessellated patches, straight in the mesh's vertices: (n+1) x (n+1) per patch,
// patch after patch, row i along u and column j along v. The groups read the
// positions and write the texture coordinates.
struct Grid {
    int n;
    std::vector<Vertex>& vertices;
    size_t index(int patch, int i, int j) const {
        return static_cast<size_t>((patch * (n + 1) + i) * (n + 1) + j);
    }
    const glm::vec3& at(int patch, int i, int j) const { return vertices[index(patch, i, j)].position; }
    glm::vec2& uv_at(int patch, int i, int j) { return vertices[index(patch, i, j)].uv; }
};

glm::vec2 around_axis(const glm::vec3& p) { return glm::vec2(p.x - kAxisX, p.z); }

float triangle_area(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return 0.5f * glm::length(glm::cross(b - a, c - a));
}

// Per step of a group's profile (rows q and q+1 in the group's direction, over all
// its rings): the mean distance between the rows and the area of the strip between
// them (summed over the ring), so both are the same for the four patches of a ring.
struct ProfileSteps {
    std::vector<float> length, area;
};
ProfileSteps profile_steps(const Grid& g, std::span<const Ring> rings) {
    ProfileSteps out;
    const int n = g.n;
    for (const Ring& ring : rings)
        for (int q = 0; q < n; ++q) {
            int i0 = ring.reversed ? n - q : q, i1 = ring.reversed ? n - q - 1 : q + 1;
            double len = 0, area = 0;
            for (int k = 0; k < 4; ++k)
                for (int j = 0; j <= n; ++j) {
                    len += glm::length(g.at(ring.first + k, i1, j) - g.at(ring.first + k, i0, j));
                    if (j == n) continue;
                    const glm::vec3 &a = g.at(ring.first + k, i0, j), &b = g.at(ring.first + k, i1, j),
                                    &c = g.at(ring.first + k, i0, j + 1), &d = g.at(ring.first + k, i1, j + 1);
                    area += triangle_area(a, b, c) + triangle_area(c, b, d);
                }
            out.length.push_back(static_cast<float>(len / (4 * (n + 1))));
            out.area.push_back(static_cast<float>(area));
        }
    return out;
}

// Rim, body and bottom: s = angle round the axis / 2 pi, t = arc length down the
// profile / pi. Each patch's angles are unwrapped about its own centre, so s is
// continuous inside a patch and jumps by exactly 1 between the patches either side of
// the wrap, which the fur function's rounded s frequency does not see.
void parametrise_pot(Grid& g, const std::array<std::array<glm::vec3, 16>, 32>& cps) {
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

}  // namespace

Mesh make_teapot(int n) {
    Mesh m;
    m.name = "teapot";

    std::array<std::array<glm::vec3, 16>, 32> cps;
    for (size_t p = 0; p < 32; ++p)
        for (size_t k = 0; k < 16; ++k) cps[p][k] = to_model(teapot_data::kPoints[static_cast<size_t>(teapot_data::kPatches[p][k])]);

    const size_t per_patch = static_cast<size_t>((n + 1) * (n + 1));
    m.vertices.reserve(32 * per_patch);
    for (size_t p = 0; p < 32; ++p)
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                PatchSample s = eval_nondegenerate(cps[p], static_cast<float>(i) / n, static_cast<float>(j) / n);
                // Newell's patches are wound so that du x dv points inwards; flip it.
                m.vertices.push_back({s.p, glm::normalize(glm::cross(s.dv, s.du)), glm::vec4(0), glm::vec2(0)});
            }
    Grid grid{n, m.vertices};
    parametrise_pot(grid, cps);
    parametrise_lid(grid);
    // The handle's band lies along its inner line (facing the body, seen only through
    // the gap), the spout's along its lower line (seen only from below).
    parametrise_tube(grid, kHandle, 0.0f);
    parametrise_tube(grid, kSpout, 0.5f);

    // Per vertex, d position / d s and d position / d t summed over its triangles
    // (weighted by area): the tangent frame follows the texture, whichever way each
    // group's s and t run over the patch. The first sum is kept in the tangent until
    // the frame is made (one temporary array less: the benchmark's allocator then
    // keeps its pages between teapots).
    std::vector<glm::vec3> dp_dt(m.vertices.size(), glm::vec3(0));
    m.indices.reserve(32 * static_cast<size_t>(n * n) * 6);
    const uint32_t row = static_cast<uint32_t>(n + 1);
    for (size_t p = 0; p < 32; ++p) {
        const uint32_t base = static_cast<uint32_t>(p * per_patch);
        auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
            const Vertex &va = m.vertices[a], &vb = m.vertices[b], &vc = m.vertices[c];
            glm::vec3 e1 = vb.position - va.position, e2 = vc.position - va.position;
            // Collapsed rows make zero-area triangles (up to float noise in the Bezier
            // sums, about 1e-9 here; real triangles are above 1e-5): drop them.
            float area2 = glm::length(glm::cross(e1, e2));
            if (area2 < 1e-7f) return;
            m.indices.insert(m.indices.end(), {a, b, c});
            glm::vec2 d1 = vb.uv - va.uv, d2 = vc.uv - va.uv;
            float det = d1.x * d2.y - d1.y * d2.x;
            if (std::abs(det) < 1e-20f) return;
            glm::vec3 ds = (e1 * d2.y - e2 * d1.y) / det, dt = (e2 * d1.x - e1 * d2.x) / det;
            float ls = glm::length(ds), lt = glm::length(dt);
            for (uint32_t v : {a, b, c}) {
                if (ls > 0) m.vertices[v].tangent += glm::vec4(ds * (area2 / ls), 0.0f);
                if (lt > 0) dp_dt[v] += dt * (area2 / lt);
            }
        };
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                uint32_t a = base + i * row + j, b = a + row;
                // Counter-clockwise around the (flipped) outward normal.
                add(a, a + 1, b);
                add(a + 1, b + 1, b);
            }
    }

    // Weld normals across seams: vertices at one position whose normals roughly agree
    // share their average, so patch borders shade smoothly; creases (the handle
    // meeting the body) stay sharp. Where the texture runs on across the seam too (the
    // same s, modulo its period 1, and t) the texture directions are shared likewise,
    // so the strands' lean does not change at a patch border either.
    auto frame = [&](Vertex& v, glm::vec3 normal, glm::vec3 ds, glm::vec3 dt) {
        v.normal = glm::normalize(normal);
        glm::vec3 t = orthogonal_tangent(v.normal, ds);
        v.tangent = glm::vec4(t, glm::dot(glm::cross(v.normal, t), dt) >= 0.0f ? 1.0f : -1.0f);
    };
    // Only a patch's border rows and columns can lie on another patch; the rest are
    // points of their own. The borders are sorted by their position on a 1e-4 grid
    // packed into one integer (the model lies within +-2 units: 16 bits a coordinate
    // hold it), and a run of equal keys is one point. (A map of every vertex took
    // most of the tessellation's time.)
    std::vector<std::pair<uint64_t, uint32_t>> keys;
    keys.reserve(32 * static_cast<size_t>(4 * n));
    for (uint32_t k = 0; k < m.vertices.size(); ++k) {
        uint32_t i = k % static_cast<uint32_t>(per_patch) / row, j = k % row, last_row = static_cast<uint32_t>(n);
        Vertex& v = m.vertices[k];
        if (i != 0 && j != 0 && i != last_row && j != last_row) {
            frame(v, v.normal, glm::vec3(v.tangent), dp_dt[k]);
            continue;
        }
        glm::vec3 p = v.position * 1e4f;
        uint64_t key = 0;
        for (int c = 0; c < 3; ++c) key = (key << 16) | (static_cast<uint64_t>(std::lround(p[c]) + 32768) & 0xffffu);
        keys.emplace_back(key, k);
    }
    std::sort(keys.begin(), keys.end());
    // Each point's vertices are worked out from what they were and written once the
    // whole point is done.
    std::vector<std::pair<uint32_t, Vertex>> done;
    for (size_t first = 0, last; first < keys.size(); first = last) {
        for (last = first + 1; last < keys.size() && keys[last].first == keys[first].first; ++last) {
        }
        done.clear();
        for (size_t a = first; a < last; ++a) {
            const uint32_t k = keys[a].second;
            glm::vec3 sum(0), ds(0), dt(0);
            for (size_t b = first; b < last; ++b) {
                const uint32_t o = keys[b].second;
                if (glm::dot(m.vertices[k].normal, m.vertices[o].normal) <= 0.3f) continue;
                sum += m.vertices[o].normal;
                glm::vec2 d = m.vertices[k].uv - m.vertices[o].uv;
                if (std::abs(d.x - std::round(d.x)) < 1e-4f && std::abs(d.y) < 1e-4f) {
                    ds += glm::vec3(m.vertices[o].tangent);
                    dt += dp_dt[o];
                }
            }
            Vertex v = m.vertices[k];
            frame(v, sum, ds, dt);
            done.emplace_back(k, v);
        }
        for (const auto& [k, v] : done) m.vertices[k] = v;
    }
    return m;
}

}  // namespace furlab
