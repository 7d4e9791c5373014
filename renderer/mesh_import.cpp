// mesh_import.cpp: reading a mesh file with assimp (see mesh_import.hpp) and turning
// assimp's failures into one readable line. The bytes come through io/file_read (the
// regular-file check and the size cap); they are handed to assimp from memory, except
// for a .gltf, whose buffers are separate files that assimp must find by path.
// Not here: preparing the mesh (mesh_prep.cpp).
#include "renderer/mesh_import.hpp"

#include "io/file_read.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>

namespace furlab {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// assimp's messages, readable: without the name it gives a file read from memory,
// and with the common cases said in an artist's words.
std::string readable(std::string msg) {
    const std::string magic = "$$$___magic___$$$";
    for (size_t at; (at = msg.find(magic)) != std::string::npos;) {
        size_t end = msg.find_first_of("\" ", at + magic.size());
        msg.erase(at, (end == std::string::npos ? msg.size() : end) - at);
    }
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == '.' || msg.back() == ' ')) msg.pop_back();
    if (msg.find("No suitable reader") != std::string::npos)
        return "not a mesh file furlab can read (the content is none of OBJ, glTF, FBX, PLY, STL or Collada)";
    if (msg.empty()) return "cannot be read as a mesh";
    return "cannot be read as a mesh: " + msg;
}

void append(const aiMesh& am, RawMesh& raw) {
    const uint32_t base = static_cast<uint32_t>(raw.positions.size());
    for (unsigned i = 0; i < am.mNumVertices; ++i) {
        const aiVector3D& p = am.mVertices[i];
        raw.positions.emplace_back(p.x, p.y, p.z);
        if (am.mNormals) raw.normals.emplace_back(am.mNormals[i].x, am.mNormals[i].y, am.mNormals[i].z);
        if (am.mTextureCoords[0]) raw.uvs.emplace_back(am.mTextureCoords[0][i].x, am.mTextureCoords[0][i].y);
    }
    for (unsigned f = 0; f < am.mNumFaces; ++f) {
        const aiFace& face = am.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines: no surface
        for (int k = 0; k < 3; ++k) raw.indices.push_back(base + face.mIndices[k]);
    }
}

}  // namespace

std::optional<Mesh> import_mesh(const std::filesystem::path& path, std::string& error) {
    const std::string name = path.string();
    std::optional<std::string> bytes = read_file(path, kMaxMeshBytes, error);
    if (!bytes) return std::nullopt;
    if (bytes->empty()) {
        error = name + ": is empty";
        return std::nullopt;
    }
    const std::string ext = lower_extension(path);
    Assimp::Importer importer;
    // Points and lines are dropped by SortByPType's removal; every mesh is merged
    // through its node transforms by PreTransformVertices.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType |
                           aiProcess_ValidateDataStructure;
    const aiScene* scene = ext == "gltf" ? importer.ReadFile(name, flags)
                                         : importer.ReadFileFromMemory(bytes->data(), bytes->size(), flags, ext.c_str());
    if (!scene) {
        std::string msg = importer.GetErrorString();
        // SortByPType removing every primitive leaves a scene with no meshes.
        if (msg.find("no meshes") != std::string::npos || msg.find("No meshes") != std::string::npos)
            error = name + ": has no faces (points or lines only, or nothing): no surface to grow fur on";
        else
            error = name + ": " + readable(msg);
        return std::nullopt;
    }
    RawMesh raw;
    bool all_normals = true, all_uvs = true;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
        all_normals &= scene->mMeshes[i]->mNormals != nullptr;
        all_uvs &= scene->mMeshes[i]->mTextureCoords[0] != nullptr;
    }
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) append(*scene->mMeshes[i], raw);
    // Normals or UVs only count where every merged mesh has them.
    if (!all_normals) raw.normals.clear();
    if (!all_uvs) raw.uvs.clear();
    std::optional<Mesh> mesh = prepare_mesh(std::move(raw), error);
    if (!mesh) {
        error = name + ": " + error;
        return std::nullopt;
    }
    mesh->name = path.filename().string();
    return mesh;
}

}  // namespace furlab
