// silhouette_edges.hpp: the general silhouette fix the seed's author wanted: fins on
// the silhouette edges of any mesh. Edge adjacency is built once per mesh (welding
// vertices by position, so UV seams and patch borders are not mistaken for borders);
// each frame the edges between a face that faces the eye and one that does not are
// turned into fin quads. Pure CPU: no GL.
#pragma once

#include "geometry/mesh.hpp"

#include <vector>

namespace furlab {

struct FinVertex {
    Vertex vertex;   // the root on the surface (position, normal, frame, uv)
    float height;    // 0 at the root, 1 at the fur tip
    glm::vec3 lag{0.0f};  // the root's drag on a moving skin (renderer_skin.cpp)
};

class SilhouetteEdges {
public:
    struct Edge {
        uint32_t a, b;        // vertex indices (of the first face that has the edge)
        int32_t face0, face1; // face1 < 0 for a border edge
    };
    // The costly part of the construction (welding, the edge map, face frames), with
    // no GL and no reference kept, so a big model's load builds it on a worker thread.
    struct Adjacency {
        std::vector<Edge> edges;
        std::vector<glm::vec3> face_normal, face_center;
    };
    static Adjacency adjacency(const Mesh& mesh);
    SilhouetteEdges(const Mesh& mesh, Adjacency&& built);
    explicit SilhouetteEdges(const Mesh& mesh);

    // Fin quads (two triangles each, six vertices) for every silhouette edge as seen
    // from `eye` (mesh space). Border edges (one face) count when their face faces
    // the eye. Returns the number of edges used.
    size_t build_fins(const glm::vec3& eye, std::vector<FinVertex>& out) const;

    size_t edge_count() const { return edges_.size(); }

    // The fins from here on stand on `vertices` (the mesh's, posed: a skinned frame;
    // kept by reference) with each root's drag `lags`, or on the mesh's own again with
    // nullptr (no drag). The adjacency stays.
    void pose(const std::vector<Vertex>* vertices, const std::vector<glm::vec3>* lags);

private:
    const Mesh& mesh_;
    const std::vector<Vertex>* vertices_;
    const std::vector<glm::vec3>* lags_ = nullptr;
    std::vector<Edge> edges_;
    std::vector<glm::vec3> face_normal_, face_center_;
};

}  // namespace furlab
