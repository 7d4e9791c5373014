// skeleton_import.hpp: a scene that moves (joints, or clips on its nodes) read from assimp
// into a Mesh with its Skeleton (skeleton.hpp), instead of baking every node into the vertices
// as aiProcess_PreTransformVertices does for a still scene. Runs in the import worker,
// with mesh_import.cpp. Not here: posing (skeleton.cpp), the wire (skeleton_wire.cpp).
#pragma once

#include "geometry/mesh.hpp"

#include <optional>
#include <string>
#include <vector>

struct aiScene;

namespace furlab {

// Whether the scene has joints or clips, so it takes import_skeletal's way.
bool scene_moves(const aiScene& scene);

// The scene's meshes merged in their bind pose (each through its node's rest
// transform, as a still import places it), prepared (prepare_mesh), with the skin,
// the joints and the clips; centred and scaled over the bounds of every clip, not only
// the rest pose, so a character that swings its arms stays in frame. A vertex with
// more than four joints keeps its strongest four (one warning says how many did); a
// vertex of a skinned mesh with no joint follows its mesh's node. nullopt with
// `error` (no "FILE: ") when the skeleton is unusable (skeleton_problem's cases).
std::optional<Mesh> import_skeletal(const aiScene& scene, std::string& error, std::vector<std::string>& warnings);

}  // namespace furlab
