// skeleton_wire.hpp: a mesh's skeleton and skin as bytes for the import worker's mesh record,
// and back (skeleton_wire.cpp says how the parent trusts none of it). Not here: the
// record's framing (mesh_wire.hpp).
#pragma once

#include "geometry/mesh.hpp"

#include <string>
#include <string_view>

namespace furlab::wire {

// "" for a mesh without a skeleton.
std::string skeleton_bytes(const Mesh& mesh);

// Fills mesh.skeleton and mesh.skin from `bytes` ("" leaves none); false with `error` when
// they are malformed or the skeleton does not fit the mesh's vertices (skeleton_problem).
bool read_skeleton(std::string_view bytes, Mesh& mesh, std::string& error);

}  // namespace furlab::wire
