// teapot_parts.hpp: the steps of make_teapot (teapot.cpp says why each is as it is),
// shared by its files: the patch groups and Bezier evaluation (teapot_patches.cpp),
// the texture coordinates of each group (teapot_uv.cpp), and the triangles, tangent
// frames and seam weld (teapot_frame.cpp). Internal to geometry/: make_teapot
// (mesh.hpp) is the interface.
#pragma once

#include "geometry/mesh.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace furlab::teapot_parts {

// Newell's frame is z up and about 6.5 wide; ours is y up with the model centred,
// scaled so the body's radius is 1 like the sphere's: the same fur length and
// frequency then give the same strands on both.
inline constexpr float kScale = 0.5f;
glm::vec3 to_model(const std::array<float, 3>& p);
// Newell's z axis (x = y = 0), round which rim, body, bottom, lid and knob turn.
inline constexpr float kAxisX = -0.2625f * kScale;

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
inline constexpr std::array<Ring, 4> kPot = {{{0, false}, {4, false}, {8, false}, {28, true}}};
// Knob (u from the top, a collapsed row, down to the neck), then the lid out to its
// edge, which is free: the lid rests in the opening without touching the rim.
inline constexpr std::array<Ring, 2> kLid = {{{20, false}, {24, false}}};
// A tube segment: two mirrored halves whose v runs round one half each, `a` from
// one mirror line (z = 0) to the other over z > 0 and `b` back over z < 0; u runs
// along the tube, and a segment's last row is the next one's first.
struct Segment {
    int a, b;
};
// Handle from its upper end on the body to its lower end on the body (both ends are
// creases: the handle enters the body there); spout from the body out to the open tip.
inline constexpr std::array<Segment, 2> kHandle = {{{12, 13}, {14, 15}}};
inline constexpr std::array<Segment, 2> kSpout = {{{16, 17}, {18, 19}}};

struct PatchSample {
    glm::vec3 p, du, dv;
};
using ControlPoints = std::array<glm::vec3, 16>;

PatchSample eval(const ControlPoints& cp, float u, float v);
// Derivatives at (u, v), taken a little inside the patch where one of them vanishes
// (a row collapsed to a point): the limit direction is what the surface has there.
PatchSample eval_nondegenerate(const ControlPoints& cp, float u, float v);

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

inline glm::vec2 around_axis(const glm::vec3& p) { return glm::vec2(p.x - kAxisX, p.z); }

// Per step of a group's profile (rows q and q+1 in the group's direction, over all
// its rings): the mean distance between the rows and the area of the strip between
// them (summed over the ring), so both are the same for the four patches of a ring.
struct ProfileSteps {
    std::vector<float> length, area;
};
ProfileSteps profile_steps(const Grid& g, std::span<const Ring> rings);

// Texture coordinates of the groups (teapot_uv.cpp).
void parametrise_pot(Grid& g, const std::array<ControlPoints, 32>& cps);
void parametrise_lid(Grid& g);
void parametrise_tube(Grid& g, std::span<const Segment> segments, float band_at);

// The triangles of the (n+1) x (n+1) grids into m.indices, with each vertex's
// area-weighted d position / d s summed into its tangent; returns the same sums of
// d position / d t (teapot_frame.cpp).
std::vector<glm::vec3> add_triangles(Mesh& m, int n);
// The final normals and tangent frames, welded across the patch seams.
void weld_seams(Mesh& m, int n, const std::vector<glm::vec3>& dp_dt);

}  // namespace furlab::teapot_parts
