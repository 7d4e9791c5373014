// silhouette_edges.cpp: edge adjacency and per-frame fin generation (see header).
#include "geometry/silhouette_edges.hpp"

#include <glm/geometric.hpp>

#include <unordered_map>

namespace furlab {

SilhouetteEdges::SilhouetteEdges(const Mesh& mesh) : SilhouetteEdges(mesh, adjacency(mesh)) {}

SilhouetteEdges::SilhouetteEdges(const Mesh& mesh, Adjacency&& built)
    : mesh_(mesh), vertices_(&mesh.vertices), edges_(std::move(built.edges)), face_normal_(std::move(built.face_normal)),
      face_center_(std::move(built.face_center)) {}

SilhouetteEdges::Adjacency SilhouetteEdges::adjacency(const Mesh& mesh) {
    Adjacency adj;
    std::vector<Edge>& edges_ = adj.edges;
    // Vertices at one position (to 1e-5) are one point: seams are not borders.
    const std::vector<uint32_t> weld = weld_positions(mesh);
    FaceFrames frames = face_frames(mesh);
    adj.face_normal = std::move(frames.normal);
    adj.face_center = std::move(frames.center);
    std::unordered_map<uint64_t, size_t> edge_of;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        for (int k = 0; k < 3; ++k) {
            uint32_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
            uint32_t wa = weld[a], wb = weld[b];
            if (wa == wb) continue;
            uint64_t key = wa < wb ? (uint64_t{wa} << 32 | wb) : (uint64_t{wb} << 32 | wa);
            auto [it, inserted] = edge_of.emplace(key, edges_.size());
            if (inserted) edges_.push_back({a, b, static_cast<int32_t>(t), -1});
            else if (edges_[it->second].face1 < 0) edges_[it->second].face1 = static_cast<int32_t>(t);
        }
    }
    return adj;
}

void SilhouetteEdges::pose(const std::vector<Vertex>* vertices, const std::vector<glm::vec3>* lags) {
    vertices_ = vertices ? vertices : &mesh_.vertices;
    lags_ = vertices ? lags : nullptr;
    FaceFrames f{std::move(face_normal_), std::move(face_center_)};
    face_frames(mesh_.indices, *vertices_, f);
    face_normal_ = std::move(f.normal);
    face_center_ = std::move(f.center);
}

size_t SilhouetteEdges::build_fins(const glm::vec3& eye, std::vector<FinVertex>& out) const {
    out.clear();
    auto faces_eye = [&](int32_t f) {
        return glm::dot(face_normal_[static_cast<size_t>(f)], eye - face_center_[static_cast<size_t>(f)]) > 0.0f;
    };
    size_t used = 0;
    for (const Edge& e : edges_) {
        bool f0 = faces_eye(e.face0);
        bool silhouette = e.face1 < 0 ? f0 : f0 != faces_eye(e.face1);
        if (!silhouette) continue;
        ++used;
        const Vertex& a = (*vertices_)[e.a];
        const Vertex& b = (*vertices_)[e.b];
        const glm::vec3 la = lags_ ? (*lags_)[e.a] : glm::vec3(0.0f), lb = lags_ ? (*lags_)[e.b] : glm::vec3(0.0f);
        FinVertex ra{a, 0.0f, la}, rb{b, 0.0f, lb}, ta{a, 1.0f, la}, tb{b, 1.0f, lb};
        out.insert(out.end(), {ra, rb, tb, ra, tb, ta});
    }
    return used;
}

}  // namespace furlab
