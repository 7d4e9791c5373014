// front_faces.cpp: front-facing triangle selection (see header).
#include "geometry/front_faces.hpp"

#include <glm/geometric.hpp>

namespace furlab {

FrontFaces::FrontFaces(const Mesh& mesh) : indices_(mesh.indices) {
    FaceFrames f = face_frames(mesh);
    normal_ = std::move(f.normal);
    center_ = std::move(f.center);
}

void FrontFaces::pose(const std::vector<Vertex>& vertices) {
    FaceFrames f{std::move(normal_), std::move(center_)};
    face_frames(indices_, vertices, f);
    normal_ = std::move(f.normal);
    center_ = std::move(f.center);
}

void FrontFaces::select(const glm::vec3& eye, float margin, std::vector<uint32_t>& out) const {
    out.clear();
    const float margin2 = margin * margin;
    for (size_t t = 0; t < normal_.size(); ++t) {
        glm::vec3 to_eye = eye - center_[t];
        float d = glm::dot(normal_[t], to_eye);
        // cos(angle) > -margin without a square root: d > 0, or d^2 < margin^2 |to_eye|^2.
        if (d > 0.0f || d * d < margin2 * glm::dot(to_eye, to_eye))
            out.insert(out.end(), &indices_[3 * t], &indices_[3 * t] + 3);
    }
}

}  // namespace furlab
