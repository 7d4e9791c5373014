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
// The steps live in their own files (teapot_parts.hpp lists them); this one puts
// them in order.
#include "geometry/mesh.hpp"
#include "geometry/teapot_data.hpp"
#include "geometry/teapot_parts.hpp"

#include <glm/geometric.hpp>

#include <array>

namespace furlab {

using namespace teapot_parts;

Mesh make_teapot(int n) {
    Mesh m;
    m.name = "teapot";

    std::array<ControlPoints, 32> cps;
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

    std::vector<glm::vec3> dp_dt = add_triangles(m, n);
    weld_seams(m, n, dp_dt);
    return m;
}

}  // namespace furlab
