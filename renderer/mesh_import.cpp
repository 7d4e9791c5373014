// mesh_import.cpp: reading a mesh file with assimp (see mesh_import.hpp) and turning
// assimp's failures into one readable line. The bytes come through io/file_read (the
// regular-file check and the size cap); they are handed to assimp from memory, except
// for a .gltf, whose buffers are separate files that assimp must find by path.
// Not here: preparing the mesh (mesh_prep.cpp).
#include "renderer/mesh_import.hpp"

#include "io/file_read.hpp"

#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/ProgressHandler.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <list>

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

// The files a mesh names beside itself (an OBJ's .mtl) read through io/file_read too,
// relative to the mesh's folder: assimp, reading the mesh from memory, asks for them
// by the names the file gives.
class FolderIO : public Assimp::IOSystem {
public:
    explicit FolderIO(std::filesystem::path folder) : folder_(std::move(folder)) {}
    bool Exists(const char* name) const override { return std::filesystem::is_regular_file(resolve(name)); }
    char getOsSeparator() const override { return '/'; }
    Assimp::IOStream* Open(const char* name, const char* mode) override {
        if (std::string(mode).find_first_of("wa+") != std::string::npos) return nullptr;  // reads only
        std::string error;
        std::optional<std::string> bytes = read_file(resolve(name), kMaxMeshBytes, error);
        if (!bytes) return nullptr;
        held_.push_back(std::move(*bytes));
        return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(held_.back().data()), held_.back().size());
    }
    void Close(Assimp::IOStream* stream) override { delete stream; }

private:
    std::filesystem::path resolve(const char* name) const {
        std::filesystem::path p(name);
        return p.is_absolute() ? p : folder_ / p;
    }
    std::filesystem::path folder_;
    std::list<std::string> held_;  // the bytes the open streams read (freed with the importer)
};

// assimp's progress (reading, then its post-processing) to the caller's, scaled to
// 0..0.8. A false from the caller is kept: assimp does not stop every reader on it,
// so import_mesh checks `cancelled` once assimp returns and drops what it read.
class Progress : public Assimp::ProgressHandler {
public:
    Progress(const ImportProgress& to, bool& cancelled) : to_(to), cancelled_(cancelled) {}
    bool Update(float percentage) override {
        if (percentage >= 0.0f) last_ = std::clamp(percentage, last_, 1.0f);
        if (!cancelled_ && !to_(0.8f * last_)) cancelled_ = true;
        return !cancelled_;
    }

private:
    const ImportProgress& to_;
    bool& cancelled_;
    float last_ = 0.0f;
};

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

// The first colour texture of the materials the meshes use, into `mesh` (see Mesh).
// A texture inside the file is kept only when it is compressed (PNG, JPEG bytes):
// raw texel arrays are rare enough not to be worth a second upload path.
void find_color_texture(const aiScene& scene, const std::filesystem::path& file, Mesh& mesh) {
    for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
        const unsigned index = scene.mMeshes[i]->mMaterialIndex;
        if (index >= scene.mNumMaterials) continue;
        const aiMaterial& mat = *scene.mMaterials[index];
        aiString path;
        if (mat.GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS &&
            mat.GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS)
            continue;
        const std::string name = path.C_Str();
        if (name.empty()) continue;
        if (const aiTexture* embedded = scene.GetEmbeddedTexture(path.C_Str())) {
            if (embedded->mHeight != 0) continue;
            mesh.color_texture = file.string() + "#" + name;
            mesh.color_texture_bytes.assign(reinterpret_cast<const char*>(embedded->pcData), embedded->mWidth);
            return;
        }
        std::filesystem::path texture(name);
        if (texture.is_relative()) texture = file.parent_path() / texture;
        mesh.color_texture = texture.lexically_normal().string();
        return;
    }
}

}  // namespace

std::optional<Mesh> import_mesh(const std::filesystem::path& path, std::string& error,
                                const ImportProgress& progress) {
    const std::string name = path.string();
    bool cancelled = false;
    // Asks the caller at a step outside assimp; true when the import is to stop.
    auto stop_at = [&](float fraction) {
        if (!cancelled && progress && !progress(fraction)) cancelled = true;
        if (cancelled) error = name + ": cancelled";
        return cancelled;
    };
    if (stop_at(0.0f)) return std::nullopt;
    std::optional<std::string> bytes = read_file(path, kMaxMeshBytes, error);
    if (!bytes) return std::nullopt;
    if (bytes->empty()) {
        error = name + ": is empty";
        return std::nullopt;
    }
    const std::string ext = lower_extension(path);
    Assimp::Importer importer;
    // The importer owns it; a .gltf is read by path, its buffers found by assimp.
    if (ext != "gltf") importer.SetIOHandler(new FolderIO(path.parent_path()));
    if (progress) importer.SetProgressHandler(new Progress(progress, cancelled));  // owned by it too
    // Points and lines are dropped by SortByPType's removal; every mesh is merged
    // through its node transforms by PreTransformVertices.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType |
                           aiProcess_ValidateDataStructure;
    const aiScene* scene = ext == "gltf" ? importer.ReadFile(name, flags)
                                         : importer.ReadFileFromMemory(bytes->data(), bytes->size(), flags, ext.c_str());
    if (stop_at(0.8f)) return std::nullopt;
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
    if (stop_at(0.85f)) return std::nullopt;
    std::optional<Mesh> mesh = prepare_mesh(std::move(raw), error);
    if (stop_at(1.0f)) return std::nullopt;
    if (!mesh) {
        error = name + ": " + error;
        return std::nullopt;
    }
    mesh->name = path.filename().string();
    find_color_texture(*scene, path, *mesh);
    return mesh;
}

}  // namespace furlab
