// mesh.hpp: a CPU triangle mesh with everything the fur shaders need per vertex
// (position, unit normal, tangent with handedness, texture coordinates), plus the
// generators for the built-in models. No GL here; gpu_mesh uploads a Mesh.
#pragma once

#include "geometry/skeleton.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace furlab {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;   // unit length
    glm::vec4 tangent;  // xyz: unit, orthogonal to normal, along +s; w: +-1 so that
                        // w * cross(normal, tangent) points along +t
    glm::vec2 uv;       // (s, t) fed to the fur function
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return (min + max) * 0.5f; }
};

struct Mesh {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from outside
    // The colour texture of the file's material (glTF baseColorTexture, OBJ map_Kd),
    // what color_map falls back to: a path resolved against the mesh file's folder, or
    // for a texture inside the file "FILE#*N" with its bytes (PNG or JPEG) here.
    std::string color_texture;
    std::string color_texture_bytes;
    // The up axis the file states ("y" or "z"; FBX's UpAxis, glTF's and Collada's Y
    // after assimp), "" where it says nothing: what up_axis "file" follows.
    std::string up_axis;
    // How it moves, where the file has joints or clips (skeleton.hpp): a skin entry a
    // vertex, or none; the vertices are then the bind pose.
    std::vector<VertexSkin> skin;
    Skeleton skeleton;

    size_t triangle_count() const { return indices.size() / 3; }
    Bounds bounds() const;
};

// The seed's "hair ball": a unit UV sphere, s around the equator and t from pole to
// pole, both in [0, 1], so the seed's sin(2 f s) and sin(f t) make square cells.
Mesh make_sphere(int segments = 48, int rings = 24);

// Newell's Utah teapot, tessellated from its 32 bicubic Bezier patches with
// `subdivisions` quads per patch side; y up, centred, body radius 1 (height 1.575).
// Its texture coordinates run on from patch to patch (s modulo 1 where it goes round)
// at the sphere's rate, so strands have the sphere's size (teapot.cpp says where they
// cannot). The vertices are laid out patch by patch, (subdivisions + 1)^2 each.
Mesh make_teapot(int subdivisions = 10);

// Unit normal (zero for a degenerate triangle) and centroid of every triangle, for
// the per-frame facing tests of the shells and the fins.
struct FaceFrames {
    std::vector<glm::vec3> normal, center;
};
FaceFrames face_frames(const Mesh& mesh);
// The same for the mesh's triangles over other vertices (a pose), into `f`.
void face_frames(const std::vector<uint32_t>& indices, const std::vector<Vertex>& vertices, FaceFrames& f);

// Welding by position: for each vertex, the index of the first vertex at the same
// point (its own where it is the first), so two vertices are one point exactly when
// their entries are equal, and the entries order points as they first appear.
// `cells_per_unit` > 0 snaps each coordinate to a grid of that many cells a unit first
// (kWeldGrid for the analyses of the mesh: silhouette edges, UV seams), so the two
// copies of a seam vertex weld even when their generator computed them apart by
// rounding (cos(2 pi) against cos(0)); 0 compares exactly (the importer's smooth
// normals and degenerate test, mesh_prep.cpp, which must neither merge distinct
// nearby points of a fine model nor drop its small triangles as degenerate; the
// copies an importer splits are bit-equal). -0 and +0 are one point either way.
inline constexpr float kWeldGrid = 1e5f;  // cells a unit: meshes are scaled to radius 1
std::vector<uint32_t> weld_positions(std::span<const glm::vec3> positions, float cells_per_unit);
std::vector<uint32_t> weld_positions(const Mesh& mesh, float cells_per_unit = kWeldGrid);

// Makes `tangent` orthogonal to `normal` and unit length (Gram-Schmidt), choosing any
// perpendicular when the two are parallel, so no tangent is ever NaN.
glm::vec3 orthogonal_tangent(glm::vec3 normal, glm::vec3 tangent);

}  // namespace furlab
