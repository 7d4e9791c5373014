// mesh_import.hpp: an artist's mesh file (OBJ, glTF 2.0 .gltf/.glb, FBX, PLY, STL,
// Collada) read with assimp into the one Mesh type the fur draws, prepared the way
// the built-in models are: every mesh of the scene merged through its node
// transforms, triangulated, degenerate triangles dropped, smooth normals where the
// file has none (welded by position, so UV seams and hard edges do not split them),
// tangents from the UVs, centred and scaled to a bounding sphere of radius 1 (so
// `length` means the same on every model). A file that does not load gives one
// readable line. The material's colour texture is found (Mesh::color_texture);
// reading it is the renderer's. This is the importer itself, run inside the import
// worker process: everything else imports through mesh_worker's import_mesh, where a
// crash, a memory bomb or a hang of assimp cannot take the caller down.
// Not here: drawing, caching by path (the Renderer), the worker (mesh_worker).
#pragma once

#include "geometry/mesh.hpp"
#include "geometry/model_folder_io.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace furlab {

// Far above any mesh an artist tunes fur on, far below what would hurt.
inline constexpr size_t kMaxMeshBytes = size_t{1} << 30;  // 1 GiB

// How far an import has come (0 to 1, rising); returning false cancels it. Called on
// the importing thread (the editor imports on a worker, ui stays responsive).
using ImportProgress = std::function<bool(float fraction)>;

// What an import did besides the mesh: every file assimp asked for (with verdicts),
// and the warnings (a side file or texture refused or missing: "FILE: NAME (why)").
struct ImportReport {
    ModelFileLog files;
    std::vector<std::string> warnings;
};

// The mesh in `path`, prepared, imported in this process; nullopt with `error` =
// "FILE: what is wrong". Only the formats mesh_formats lists, each by its own
// importer. With `progress`, told how far it has come: assimp's reading (to 0.8)
// then the preparation; when it returns false the import stops at the next report
// and gives nullopt with `error` = "FILE: cancelled".
std::optional<Mesh> import_mesh_here(const std::filesystem::path& path, std::string& error,
                                     const ImportProgress& progress = {}, ImportReport* report = nullptr);

// What the importer knows of a mesh before preparation: positions and triangles,
// with normals and UVs where the file had them (empty otherwise).
struct RawMesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;  // triangles
};

// Turns a raw mesh into a Mesh fit for fur (see the file's opening); nullopt with
// `error` (no "FILE: " prefix) when nothing fit remains: "no faces", "no surface to
// grow fur on", coordinates that are not finite, indices out of range.
// With `placed`, also says where each vertex of the Mesh came from (its index in
// `raw`: a mesh without UVs splits vertices by chart) and the centring and scaling
// applied, unit = (file - centre) / radius, so a skeleton can follow (skeleton_import.cpp).
struct Placement {
    std::vector<uint32_t> source;
    glm::dvec3 centre{0.0};
    double radius = 1.0;
};
std::optional<Mesh> prepare_mesh(RawMesh raw, std::string& error, Placement* placed = nullptr);

// Whether a mesh's texture coordinates can carry the fur function: present, finite
// and covering some area (scans and CAD exports often have none, or all zero).
bool has_usable_uvs(const RawMesh& raw);

}  // namespace furlab
