// mesh_import.cpp: reading a mesh file with assimp (see mesh_import.hpp) and turning
// assimp's failures into one readable line. The bytes come through io/file_read (the
// regular-file check and the size cap), and every other file assimp opens through
// model_folder_io (the folder rule). This runs inside the import worker
// (mesh_worker), where a crash or a balloon cannot take the editor down.
// Not here: preparing the mesh (mesh_prep.cpp).
#include "geometry/mesh_import.hpp"

#include "io/file_read.hpp"
#include "geometry/mesh_formats.hpp"
#include "geometry/model_folder_io.hpp"
#include "geometry/skeleton_import.hpp"

#include <assimp/BaseImporter.h>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <sstream>

namespace furlab {
namespace {

// assimp's messages, readable: without the name it gives a file read from memory,
// and with the common cases said in an artist's words.
std::string readable(std::string msg) {
    const std::string magic = "$$$___magic___$$$";
    for (size_t at; (at = msg.find(magic)) != std::string::npos;) {
        size_t end = msg.find_first_of("\" ", at + magic.size());
        msg.erase(at, (end == std::string::npos ? msg.size() : end) - at);
    }
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == '.' || msg.back() == ' ')) msg.pop_back();
    if (msg.empty()) return "cannot be read as a mesh";
    // assimp's check of a clip: a key after the clip's end is a key out of order (the
    // clip ends at its last key).
    if (msg.find("Keys[") != std::string::npos && msg.find("mDuration") != std::string::npos)
        return "has a clip whose keys are out of order or past its end (" + msg + ")";
    return "cannot be read as a mesh: " + msg;
}

// Leaves only the importers whose extension list holds `ext` (assimp would otherwise
// try every one of its forty on a file none claims, by content). A glTF goes to the
// glTF 2.0 importer alone, as docs/models-and-maps.md lists. The unregistered ones are
// not deleted by assimp (they are ours now), so they are deleted here.
void keep_importers_for(Assimp::Importer& importer, const std::string& ext) {
    for (size_t i = importer.GetImporterCount(); i-- > 0;) {
        const aiImporterDesc* d = importer.GetImporterInfo(i);
        std::istringstream list(d && d->mFileExtensions ? d->mFileExtensions : "");
        bool claims = false;
        for (std::string e; list >> e;) claims |= e == ext;
        if ((ext == "gltf" || ext == "glb") && d && d->mName && std::string(d->mName).find("glTF2") == std::string::npos)
            claims = false;
        if (claims) continue;
        Assimp::BaseImporter* loader = importer.GetImporter(i);
        if (importer.UnregisterLoader(loader) == AI_SUCCESS) delete loader;
    }
}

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
// The up axis the file states. FBX keeps it in its GlobalSettings (assimp's
// metadata "UpAxis": 1 is Y, 2 is Z; a negative sign is rare and left as the axis);
// glTF is Y-up by its specification, and assimp turns a Collada file's <up_axis> into
// Y-up itself. OBJ, PLY and STL say nothing.
std::string stated_up_axis(const aiScene& scene, const std::string& extension) {
    if (extension == "gltf" || extension == "glb" || extension == "dae") return "y";
    int32_t axis = -1;
    if (extension == "fbx" && scene.mMetaData && scene.mMetaData->Get("UpAxis", axis)) {
        if (axis == 1) return "y";
        if (axis == 2) return "z";
    }
    return "";
}

void find_color_texture(const aiScene& scene, const std::filesystem::path& file, Mesh& mesh,
                        std::vector<std::string>& warnings) {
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
        texture = texture.lexically_normal();
        // A shared model may name any file as its texture: only its own folder is read.
        if (!lies_inside(texture, file.parent_path())) {
            warnings.push_back(file.string() + ": its texture " + name +
                               " lies outside the model's folder: not read");
            return;
        }
        mesh.color_texture = texture.string();
        return;
    }
}

// What every import ends with: the name, the side files' problems, the texture and
// the up axis.
std::optional<Mesh> finish(const aiScene& scene, const std::filesystem::path& given, const std::string& extension,
                           ImportReport& rep, Mesh mesh) {
    mesh.name = given.filename().string();
    // Side files that were refused or missing but did not stop the import.
    for (const std::string& p : rep.files.problems()) rep.warnings.push_back(given.string() + ": " + p + ": not read");
    find_color_texture(scene, given, mesh, rep.warnings);
    mesh.up_axis = stated_up_axis(scene, extension);
    return mesh;
}

}  // namespace

std::optional<Mesh> import_mesh_here(const std::filesystem::path& given, std::string& error,
                                     const ImportProgress& progress, ImportReport* report) {
    const std::string name = given.string();
    ImportReport local;
    ImportReport& rep = report ? *report : local;
    bool cancelled = false;
    // Asks the caller at a step outside assimp; true when the import is to stop.
    auto stop_at = [&](float fraction) {
        if (!cancelled && progress && !progress(fraction)) cancelled = true;
        if (cancelled) error = name + ": cancelled";
        return cancelled;
    };
    if (stop_at(0.0f)) return std::nullopt;
    if (std::string kind = special_file_kind(given); !kind.empty()) {
        error = name + ": is " + kind + ", not a regular file";
        return std::nullopt;
    }
    const MeshFormat* format = mesh_format_of(given);
    if (!format) {
        error = name + ": not a mesh format furlab reads (" + mesh_extensions_list() + ")";
        return std::nullopt;
    }
    std::optional<std::string> bytes = read_file(given, kMaxMeshBytes, error);
    if (!bytes) return std::nullopt;
    if (bytes->empty()) {
        error = name + ": is empty";
        return std::nullopt;
    }
    if (std::string why = check_mesh_content(*format, *bytes); !why.empty()) {
        error = name + ": " + why;
        return std::nullopt;
    }
    // Absolute, so the folder the side files must stay in is known whatever the cwd.
    const std::filesystem::path path = std::filesystem::absolute(given).lexically_normal();
    Assimp::Importer importer;
    keep_importers_for(importer, format->extension);
    // Every file assimp opens, the model again included, comes through the folder's
    // file system: read once, capped, and never from outside the model's folder.
    importer.SetIOHandler(make_model_folder_io(path, std::move(*bytes), kMaxMeshBytes, &rep.files));
    if (progress) importer.SetProgressHandler(new Progress(progress, cancelled));  // owned by it too
    // Points and lines are dropped by SortByPType's removal. A still scene's meshes
    // are then merged through their node transforms by PreTransformVertices; one that
    // moves keeps its nodes for its skeleton (skeleton_import.cpp).
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path.string(), flags);
    const bool moves = scene && scene_moves(*scene);
    if (scene && !moves) scene = importer.ApplyPostProcessing(aiProcess_PreTransformVertices);
    if (stop_at(0.8f)) return std::nullopt;
    if (!scene) {
        std::string msg = importer.GetErrorString();
        const std::vector<std::string> problems = rep.files.problems();
        // SortByPType removing every primitive leaves a scene with no meshes.
        if (!problems.empty())
            error = name + ": refers to " + problems.front() + ", so it cannot be read";
        else if (msg.find("no meshes") != std::string::npos || msg.find("No meshes") != std::string::npos)
            error = name + ": has no faces (points or lines only, or nothing): no surface to grow fur on";
        else if (msg.find("No suitable reader") != std::string::npos)
            error = name + ": the content is not " + format->name + ", which its extension ." + format->extension +
                    " says it is";
        else
            error = name + ": " + readable(msg);
        return std::nullopt;
    }
    if (moves) {
        std::optional<Mesh> mesh = import_skeletal(*scene, error, rep.warnings);
        if (stop_at(1.0f)) return std::nullopt;
        if (!mesh) {
            error = name + ": " + error;
            return std::nullopt;
        }
        for (std::string& w : rep.warnings)
            if (w.rfind(name, 0) != 0) w = name + ": " + w;
        return finish(*scene, given, format->extension, rep, std::move(*mesh));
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
    return finish(*scene, given, format->extension, rep, std::move(*mesh));
}

}  // namespace furlab
