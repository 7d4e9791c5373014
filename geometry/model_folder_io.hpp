// model_folder_io.hpp: the file system assimp sees while it imports a mesh. Every file
// assimp opens (the model itself, a glTF's buffers, an OBJ's mtllib, FBX side files)
// goes through io/file_read (regular files only, no blocking, a size cap) and must lie
// in the model's folder or below it: absolute paths, `..` escapes and symlinks leading
// out are refused, so a shared model cannot make furlab read /etc/passwd. Each file is
// read from disk once (assimp opens the model a second time by path; swapping it for
// a FIFO meanwhile changes nothing). Every name asked for is logged with its verdict,
// for tests and for the message when an import fails on a refused file.
// Not here: which importer reads the file (mesh_formats), textures (read later by
// the renderer; mesh_import checks that their paths stay in the folder too).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace Assimp {
class IOSystem;
}

namespace furlab {

// One name assimp asked for and what was done with it.
struct ModelFileAccess {
    std::string asked;   // as assimp gave it
    std::string file;    // resolved (absolute, normal form); empty when it could not be
    bool allowed = false;
    bool from_disk = false;  // read now; false when served from what was read before
    std::string why;     // for a refusal or a read error: "outside the model's folder", ...
};

struct ModelFileLog {
    std::vector<ModelFileAccess> accesses;
    // Names that were refused or failed to read, as "NAME (why)", in order, once each.
    std::vector<std::string> problems() const;
};

// Whether `file` lies in `folder` or below it once both are resolved (symlinks
// followed where they exist): the rule for every file a model or preset refers to.
bool lies_inside(const std::filesystem::path& file, const std::filesystem::path& folder);

// The file system for importing `model` (absolute), whose bytes the caller has read
// already: they are served from memory whenever assimp opens the model again. Other
// files are capped at `max_bytes` each. `log` (may be null) outlives the importer.
// The importer owns what this returns (Assimp::Importer::SetIOHandler).
Assimp::IOSystem* make_model_folder_io(const std::filesystem::path& model, std::string model_bytes,
                                       size_t max_bytes, ModelFileLog* log);

}  // namespace furlab
