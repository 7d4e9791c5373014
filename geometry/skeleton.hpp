// skeleton.hpp: what makes a mesh move: its joints, the skin that ties each vertex to up
// to four of them, and its clips (assimp's animations: keys of translation, rotation
// and scale on the scene's nodes). A mesh moved only by its nodes (a rigid part
// animated whole) is skinned too, to one joint per part with a weight of 1, so there
// is one way to pose a vertex. Everything is in the mesh's unit space (centred, radius
// 1: mesh_import.hpp); `pose` gives each joint's matrix from that rest mesh to the
// pose at a time. Pure CPU, no GL: the renderer uploads the matrices and skins on the
// GPU (renderer_skin.cpp). Not here: reading a file (skeleton_import.cpp), the wire form
// (skeleton_wire.cpp).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace furlab {

// A skin of more is a mistake or an attack, not a character: 10,000 joints are 640 KB
// of matrices a frame.
inline constexpr size_t kMaxJoints = 1024;
inline constexpr size_t kMaxClips = 256;
inline constexpr size_t kMaxKeys = size_t{1} << 22;  // over every channel of every clip

// The four strongest joints of a vertex and their weights, which sum to 1 (unused
// slots: joint 0, weight 0).
struct VertexSkin {
    uint16_t joint[4];
    float weight[4];
};

struct RigNode {
    std::string name;
    int32_t parent;   // an earlier node's index, -1 for the root
    glm::vec3 translation, scale;
    glm::quat rotation;  // the node's own transform when no clip moves it
};

struct RigJoint {
    std::string name;  // its node's
    uint32_t node;
    // From the file's bind-pose vertex to the node's space (assimp's offset matrix,
    // times the inverse of the mesh node's rest transform).
    glm::mat4 offset;
};

template <typename T>
struct Key {
    double time;  // seconds
    T value;
};

struct Channel {
    uint32_t node;
    std::vector<Key<glm::vec3>> translation, scale;
    std::vector<Key<glm::quat>> rotation;
};

struct Clip {
    std::string name;
    double duration;  // seconds, > 0
    std::vector<Channel> channels;
};

struct Skeleton {
    std::vector<RigNode> nodes;  // parents before children
    std::vector<RigJoint> joints;
    std::vector<Clip> clips;
    // The file's space to the mesh's unit space (the import's centring and scaling).
    glm::mat4 to_unit{1.0f};

    bool empty() const { return joints.empty(); }
    // The clip named `name`, or numbered (from 0) when `name` is a number; -1 if none.
    int find_clip(const std::string& name) const;
};

// The clip's time for `seconds` on a timeline: looped, or held at the ends.
double clip_time(const Clip& clip, double seconds, bool loop);

// Each joint's matrix from the rest (unit-space) mesh to clip `clip` at `time`
// (seconds, already in 0..duration), into `out` (one a joint). clip < 0: the rest
// pose, every matrix the identity.
void pose(const Skeleton& skeleton, int clip, double time, std::vector<glm::mat4>& out);

// A vertex of the rest mesh moved by the pose (CPU, for tests and the bounds).
glm::vec3 skinned(const VertexSkin& skin, const std::vector<glm::mat4>& matrices, glm::vec3 p);

// What is wrong with a skeleton and its skin for a mesh of `vertex_count` vertices, "" if
// nothing: joints past kMaxJoints, weights that do not sum to 1, joint indices out of
// range, numbers that are not finite, clips of no length or keys out of order.
std::string skeleton_problem(const Skeleton& skeleton, const std::vector<VertexSkin>& skin, size_t vertex_count);

}  // namespace furlab
