// mesh_formats.hpp: the mesh formats furlab imports, chosen by the file's extension
// alone (an OFF file named .txt or a DirectX file named .png is refused, not read by
// whichever of assimp's forty importers claims it), and a look at the bytes before
// assimp sees them: the content must be of the format the extension names, and the
// element counts a header declares must fit in the file, so a 200-byte PLY declaring
// 10^8 vertices is refused before anything is allocated. Not here: reading the mesh
// (mesh_import), the limits the import worker runs under (mesh_worker).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace furlab {

struct MeshFormat {
    std::string extension;  // lower case, no dot: "obj"
    std::string name;       // for messages: "OBJ", "binary glTF"
};

// In the order docs/models-and-maps.md lists them: OBJ, glTF (.gltf, .glb), FBX, PLY,
// STL, Collada.
const std::vector<MeshFormat>& mesh_formats();

// The format `path`'s extension names (any case); nullptr when it names none.
const MeshFormat* mesh_format_of(const std::filesystem::path& path);

// "it reads .obj, .gltf, .glb, .fbx, .ply, .stl and .dae": for the refusal message.
std::string mesh_extensions_list();

// Empty when `bytes` look like `format` and what their header declares fits in them;
// else why not, in an artist's words ("not a PLY file (no \"ply\" header)", "declares
// 100000000 vertex elements, at least 600000000 bytes, but the file has 200").
std::string check_mesh_content(const MeshFormat& format, std::string_view bytes);

}  // namespace furlab
