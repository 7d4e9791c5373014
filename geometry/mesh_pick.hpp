// mesh_pick.hpp: the point of a mesh under the cursor: the nearest triangle a ray
// meets (Moller-Trumbore, both faces), for the groom brush's circle and its dabs. A
// ray against every triangle: 6 ms of CPU a million triangles here (furlab_cpu_bench
// BM_PickMesh1M), once a frame while the brush is over the model; nothing is kept
// between calls. CPU only; not here: the ray (the camera's) or what is done at the
// point.
#pragma once

#include "geometry/mesh.hpp"

#include <glm/vec3.hpp>

#include <optional>

namespace furlab {

struct MeshHit {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f};  // the triangle's, facing the ray's origin
    float distance = 0.0f;   // along the (unit) direction
    uint32_t triangle = 0;
};

// The first hit of the ray from `origin` along unit `direction`; nullopt for a miss.
std::optional<MeshHit> pick_mesh(const Mesh& mesh, glm::vec3 origin, glm::vec3 direction);

}  // namespace furlab
