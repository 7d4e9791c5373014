// front_faces.hpp: picks, on the CPU, the triangles of a mesh that can face a given
// eye point, so the shells submit only those (see gpu_mesh.hpp for why that pays).
// Pure CPU code: no GL, so it is unit-tested and benchmarked on its own.
#pragma once

#include "geometry/mesh.hpp"

#include <vector>

namespace furlab {

class FrontFaces {
public:
    explicit FrontFaces(const Mesh& mesh);

    // Writes to `out` the indices of every triangle whose face normal is within
    // `margin` (a cosine) of facing `eye` (in the mesh's space): all triangles that
    // face the eye, plus those just past edge-on, which a shell's offset along the
    // vertex normals can still turn towards it.
    void select(const glm::vec3& eye, float margin, std::vector<uint32_t>& out) const;
    // The faces as they stand over `vertices` (the mesh's, posed: a skinned frame).
    void pose(const std::vector<Vertex>& vertices);

private:
    const std::vector<uint32_t>& indices_;
    std::vector<glm::vec3> normal_, center_;
};

}  // namespace furlab
