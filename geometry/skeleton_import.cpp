// skeleton_import.cpp: assimp's nodes, bones and animations into a Skeleton (see skeleton_import.hpp).
// Conventions: a bone's offset matrix carries a vertex from its mesh's space to the
// bone's in the bind pose, so a posed vertex is G_bone(t) * offset * v, and the mesh's
// own node places it at rest: the rest vertex is G_mesh * v (what a still import
// gives), and the joint's offset here is offset * inverse(G_mesh). A mesh without
// bones follows its node as one joint of weight 1 (offset inverse(G_mesh)).
#include "geometry/skeleton_import.hpp"

#include "geometry/mesh_import.hpp"

#include <assimp/scene.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace furlab {
namespace {

constexpr size_t kMaxNodes = 1u << 16;

glm::mat4 to_glm(const aiMatrix4x4& m) {
    glm::mat4 g;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) g[c][r] = m[r][c];
    return g;
}

struct Build {
    const aiScene& scene;
    Skeleton skeleton;
    std::unordered_map<const aiNode*, uint32_t> index;
    std::vector<glm::mat4> global;  // each node's rest transform, the scene's space
    RawMesh raw;
    std::vector<std::vector<std::pair<uint32_t, float>>> influences;  // per raw vertex
    std::map<std::pair<const aiMesh*, uint32_t>, uint32_t> node_joint;  // a part following its node
    size_t reduced = 0;
    std::string error;

    void add_node(const aiNode* n, int32_t parent) {
        if (skeleton.nodes.size() >= kMaxNodes) {
            error = "has more than " + std::to_string(kMaxNodes) + " nodes";
            return;
        }
        aiVector3D s, t;
        aiQuaternion q;
        n->mTransformation.Decompose(s, q, t);
        const uint32_t at = static_cast<uint32_t>(skeleton.nodes.size());
        skeleton.nodes.push_back({n->mName.C_Str(), parent, {t.x, t.y, t.z}, {s.x, s.y, s.z}, glm::quat(q.w, q.x, q.y, q.z)});
        index[n] = at;
        global.push_back(parent < 0 ? to_glm(n->mTransformation)
                                    : global[static_cast<size_t>(parent)] * to_glm(n->mTransformation));
        for (unsigned c = 0; c < n->mNumChildren && error.empty(); ++c) add_node(n->mChildren[c], static_cast<int32_t>(at));
    }

    uint32_t joint_for_node(const aiMesh* m, uint32_t node) {
        auto [it, fresh] = node_joint.emplace(std::pair{m, node}, static_cast<uint32_t>(skeleton.joints.size()));
        if (fresh) skeleton.joints.push_back({skeleton.nodes[node].name, node, glm::inverse(global[node])});
        return it->second;
    }

    void add_mesh(const aiMesh& am, uint32_t node) {
        const glm::mat4 g = global[node];
        const glm::mat3 gn = glm::inverseTranspose(glm::mat3(g));
        const uint32_t base = static_cast<uint32_t>(raw.positions.size());
        for (unsigned i = 0; i < am.mNumVertices; ++i) {
            const aiVector3D& p = am.mVertices[i];
            raw.positions.push_back(glm::vec3(g * glm::vec4(p.x, p.y, p.z, 1.0f)));
            if (am.mNormals) raw.normals.push_back(gn * glm::vec3(am.mNormals[i].x, am.mNormals[i].y, am.mNormals[i].z));
            if (am.mTextureCoords[0]) raw.uvs.emplace_back(am.mTextureCoords[0][i].x, am.mTextureCoords[0][i].y);
        }
        for (unsigned f = 0; f < am.mNumFaces; ++f) {
            const aiFace& face = am.mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int k = 0; k < 3; ++k) raw.indices.push_back(base + face.mIndices[k]);
        }
        influences.resize(raw.positions.size());
        const glm::mat4 to_mesh = glm::inverse(g);
        for (unsigned b = 0; b < am.mNumBones && error.empty(); ++b) {
            const aiBone& bone = *am.mBones[b];
            const aiNode* bn = scene.mRootNode->FindNode(bone.mName);
            if (!bn || !index.count(bn)) {
                error = "bone \"" + std::string(bone.mName.C_Str()) + "\" has no node in the scene";
                return;
            }
            const uint32_t j = static_cast<uint32_t>(skeleton.joints.size());
            skeleton.joints.push_back({bone.mName.C_Str(), index[bn], to_glm(bone.mOffsetMatrix) * to_mesh});
            for (unsigned w = 0; w < bone.mNumWeights; ++w) {
                const aiVertexWeight& vw = bone.mWeights[w];
                if (vw.mVertexId >= am.mNumVertices) {
                    error = "bone \"" + std::string(bone.mName.C_Str()) + "\" names vertex " +
                            std::to_string(vw.mVertexId) + ", but its mesh has " + std::to_string(am.mNumVertices);
                    return;
                }
                influences[base + vw.mVertexId].emplace_back(j, vw.mWeight);
            }
        }
        // Every vertex of a mesh without bones follows the mesh's node. A vertex of a
        // skinned mesh that no bone holds has weights summing to 0 (glTF's zero
        // weights arrive so): it would stay behind as the skin moves.
        for (unsigned i = 0; i < am.mNumVertices && error.empty(); ++i) {
            if (!influences[base + i].empty()) continue;
            if (am.mNumBones == 0) {
                influences[base + i].emplace_back(joint_for_node(&am, node), 1.0f);
                continue;
            }
            error = "vertex " + std::to_string(i) + " of mesh \"" + am.mName.C_Str() +
                    "\" has joint weights summing to 0 (no joint moves it)";
        }
    }

    void add_meshes(const aiNode* n) {
        for (unsigned k = 0; k < n->mNumMeshes && error.empty(); ++k) {
            if (n->mMeshes[k] >= scene.mNumMeshes) continue;
            add_mesh(*scene.mMeshes[n->mMeshes[k]], index[n]);
        }
        for (unsigned c = 0; c < n->mNumChildren && error.empty(); ++c) add_meshes(n->mChildren[c]);
    }

    // The strongest four, normalised; a sum of 0 (or NaN) is left for skeleton_problem to name.
    VertexSkin reduce(std::vector<std::pair<uint32_t, float>> in) {
        // Exporters list every bone with a weight of 0 too; those are not joints.
        auto zero = [](const auto& e) { return e.second == 0.0f; };
        if (!std::all_of(in.begin(), in.end(), zero)) in.erase(std::remove_if(in.begin(), in.end(), zero), in.end());
        std::stable_sort(in.begin(), in.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
        if (in.size() > 4) ++reduced;
        VertexSkin s{{0, 0, 0, 0}, {0, 0, 0, 0}};
        float sum = 0.0f;
        for (size_t k = 0; k < std::min<size_t>(4, in.size()); ++k) sum += in[k].second;
        for (size_t k = 0; k < std::min<size_t>(4, in.size()); ++k) {
            s.joint[k] = static_cast<uint16_t>(std::min<uint32_t>(in[k].first, UINT16_MAX));
            s.weight[k] = sum > 0.0f ? in[k].second / sum : in[k].second;
        }
        return s;
    }

    void add_clips() {
        for (unsigned a = 0; a < scene.mNumAnimations && skeleton.clips.size() <= kMaxClips; ++a) {
            const aiAnimation& an = *scene.mAnimations[a];
            const double tps = an.mTicksPerSecond > 0 ? an.mTicksPerSecond : 25.0;  // assimp's "unknown"
            Clip c;
            c.name = an.mName.length ? an.mName.C_Str() : "clip " + std::to_string(a);
            c.duration = an.mDuration / tps;
            for (unsigned k = 0; k < an.mNumChannels; ++k) {
                const aiNodeAnim& na = *an.mChannels[k];
                const aiNode* n = scene.mRootNode->FindNode(na.mNodeName);
                if (!n || !index.count(n)) continue;  // a node that no joint hangs from
                Channel ch;
                ch.node = index[n];
                for (unsigned i = 0; i < na.mNumPositionKeys; ++i)
                    ch.translation.push_back({na.mPositionKeys[i].mTime / tps,
                                              {na.mPositionKeys[i].mValue.x, na.mPositionKeys[i].mValue.y,
                                               na.mPositionKeys[i].mValue.z}});
                for (unsigned i = 0; i < na.mNumScalingKeys; ++i)
                    ch.scale.push_back({na.mScalingKeys[i].mTime / tps,
                                        {na.mScalingKeys[i].mValue.x, na.mScalingKeys[i].mValue.y,
                                         na.mScalingKeys[i].mValue.z}});
                for (unsigned i = 0; i < na.mNumRotationKeys; ++i) {
                    const aiQuaternion& q = na.mRotationKeys[i].mValue;
                    ch.rotation.push_back({na.mRotationKeys[i].mTime / tps, glm::quat(q.w, q.x, q.y, q.z)});
                }
                c.channels.push_back(std::move(ch));
            }
            skeleton.clips.push_back(std::move(c));
        }
    }
};

}  // namespace

bool scene_moves(const aiScene& scene) {
    if (scene.mNumAnimations > 0) return true;
    for (unsigned i = 0; i < scene.mNumMeshes; ++i)
        if (scene.mMeshes[i]->mNumBones > 0) return true;
    return false;
}

std::optional<Mesh> import_skeletal(const aiScene& scene, std::string& error, std::vector<std::string>& warnings) {
    if (!scene.mRootNode) {
        error = "holds no scene";
        return std::nullopt;
    }
    Build b{scene, {}, {}, {}, {}, {}, {}, 0, {}};
    b.add_node(scene.mRootNode, -1);
    if (b.error.empty()) b.add_meshes(scene.mRootNode);
    if (!b.error.empty()) {
        error = b.error;
        return std::nullopt;
    }
    if (b.skeleton.joints.size() > kMaxJoints) {  // before a skin is built for them
        error = skeleton_problem(b.skeleton, {}, 0);
        return std::nullopt;
    }
    bool all_normals = true, all_uvs = true;
    for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
        all_normals &= scene.mMeshes[i]->mNormals != nullptr;
        all_uvs &= scene.mMeshes[i]->mTextureCoords[0] != nullptr;
        if (scene.mMeshes[i]->mNumAnimMeshes > 0)
            warnings.push_back(std::string("mesh \"") + scene.mMeshes[i]->mName.C_Str() + "\" has " +
                               std::to_string(scene.mMeshes[i]->mNumAnimMeshes) +
                               " morph targets, which furlab does not play");
    }
    if (b.raw.normals.size() != b.raw.positions.size() || !all_normals) b.raw.normals.clear();
    if (b.raw.uvs.size() != b.raw.positions.size() || !all_uvs) b.raw.uvs.clear();
    std::vector<VertexSkin> raw_skin;
    raw_skin.reserve(b.influences.size());
    for (auto& in : b.influences) raw_skin.push_back(b.reduce(std::move(in)));
    if (b.reduced)
        warnings.push_back(std::to_string(b.reduced) +
                           " vertices have more than 4 joints; each keeps its strongest 4, renormalised");
    b.add_clips();
    Placement placed;
    std::optional<Mesh> mesh = prepare_mesh(std::move(b.raw), error, &placed);
    if (!mesh) return std::nullopt;
    Skeleton& skeleton = mesh->skeleton;
    skeleton = std::move(b.skeleton);
    const float inv_r = static_cast<float>(1.0 / placed.radius);
    skeleton.to_unit = glm::scale(glm::mat4(1.0f), glm::vec3(inv_r)) *
                  glm::translate(glm::mat4(1.0f), -glm::vec3(placed.centre));
    mesh->skin.reserve(placed.source.size());
    for (uint32_t s : placed.source) mesh->skin.push_back(raw_skin[s]);
    if (std::string why = skeleton_problem(skeleton, mesh->skin, mesh->vertices.size()); !why.empty()) {
        error = why;
        return std::nullopt;
    }
    // The frame over every clip: each sampled at up to 30 a second, within a budget;
    // the box first, then the farthest point from its middle, as prepare_mesh frames.
    const size_t budget = size_t{10'000'000} / std::max<size_t>(1, mesh->vertices.size());
    std::vector<glm::mat4> m;
    auto each_pose = [&](const auto& visit) {
        for (const Vertex& v : mesh->vertices) visit(v.position);
        for (size_t c = 0; c < skeleton.clips.size(); ++c) {
            const size_t steps = std::clamp<size_t>(static_cast<size_t>(skeleton.clips[c].duration * 30.0), 2,
                                                    std::max<size_t>(2, budget / skeleton.clips.size()));
            for (size_t s = 0; s <= steps; ++s) {
                pose(skeleton, static_cast<int>(c), skeleton.clips[c].duration * static_cast<double>(s) / steps, m);
                for (size_t i = 0; i < mesh->vertices.size(); ++i)
                    visit(skinned(mesh->skin[i], m, mesh->vertices[i].position));
            }
        }
    };
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    each_pose([&](glm::vec3 p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    });
    const glm::vec3 centre = (lo + hi) * 0.5f;
    float radius = 0.0f;
    each_pose([&](glm::vec3 p) { radius = std::max(radius, glm::length(p - centre)); });
    if (!(radius > 0.0f) || !std::isfinite(radius)) {
        error = "moves to points that are not finite numbers";
        return std::nullopt;
    }
    for (Vertex& v : mesh->vertices) v.position = (v.position - centre) / radius;
    skeleton.to_unit = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / radius)) * glm::translate(glm::mat4(1.0f), -centre) *
                  skeleton.to_unit;
    return mesh;
}

}  // namespace furlab
