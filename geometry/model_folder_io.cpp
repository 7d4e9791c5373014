// model_folder_io.cpp: the model's folder as assimp's file system (see the header):
// names resolved against the folder, refused when they lead out of it, read once
// through io/file_read and served from memory.
#include "geometry/model_folder_io.hpp"

#include "io/file_read.hpp"

#include <assimp/IOSystem.hpp>
#include <assimp/MemoryIOWrapper.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <system_error>

namespace furlab {

namespace fs = std::filesystem;

std::vector<std::string> ModelFileLog::problems() const {
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (const ModelFileAccess& a : accesses)
        if (!a.why.empty() && seen.insert(a.asked).second) out.push_back((a.file.empty() ? a.asked : a.file) + " (" + a.why + ")");
    return out;
}

bool lies_inside(const fs::path& file, const fs::path& folder) {
    std::error_code ec;
    // weakly_canonical follows the symlinks of the part that exists, so a link in the
    // folder that points out of it resolves to where it points.
    const fs::path f = fs::weakly_canonical(fs::absolute(file, ec), ec);
    if (ec) return false;
    const fs::path d = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    if (ec) return false;
    const fs::path rel = f.lexically_relative(d);
    return !rel.empty() && *rel.begin() != ".." && rel != ".";
}

namespace {

class ModelFolderIO : public Assimp::IOSystem {
public:
    ModelFolderIO(const fs::path& model, std::string bytes, size_t max_bytes, ModelFileLog* log)
        : folder_(model.parent_path()), max_bytes_(max_bytes), log_(log) {
        files_[key(model)] = std::make_shared<std::string>(std::move(bytes));
    }

    bool Exists(const char* name) const override {
        const fs::path p = resolve(name);
        if (!lies_inside(p, folder_)) return false;
        std::error_code ec;
        return files_.count(key(p)) > 0 || fs::is_regular_file(p, ec);
    }
    char getOsSeparator() const override { return '/'; }

    Assimp::IOStream* Open(const char* name, const char* mode) override {
        ModelFileAccess a;
        a.asked = name ? name : "";
        const fs::path p = resolve(a.asked.c_str());
        a.file = p.string();
        std::shared_ptr<std::string> bytes;
        if (std::string(mode ? mode : "rb").find_first_of("wa+") != std::string::npos) {
            a.why = "asked to write: furlab only reads";
        } else if (!lies_inside(p, folder_)) {
            a.why = "outside the model's folder";
        } else if (auto held = files_.find(key(p)); held != files_.end()) {
            bytes = held->second;  // read once: the model again, or a buffer named twice
        } else {
            std::string error;
            if (std::optional<std::string> read = read_file(p, max_bytes_, error)) {
                bytes = std::make_shared<std::string>(std::move(*read));
                files_[key(p)] = bytes;
                a.from_disk = true;
            } else {
                // read_file's message starts with the path: keep only its reason.
                const size_t colon = error.rfind(": ");
                a.why = colon == std::string::npos ? error : error.substr(colon + 2);
                if (a.why.rfind("cannot open (", 0) == 0) a.why = a.why.substr(13, a.why.size() - 14);
            }
        }
        a.allowed = bytes != nullptr;
        if (log_) log_->accesses.push_back(a);
        if (!bytes) return nullptr;
        return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(bytes->data()), bytes->size());
    }
    void Close(Assimp::IOStream* stream) override { delete stream; }

private:
    // A name relative to the folder (assimp mostly gives absolute ones, built from
    // the model's path), in normal form so `a/../b` is judged as `b`.
    // assimp joins an absolute name to the model's folder ("model//etc/passwd"): the
    // part after the double slash is what the file named, and is judged as such.
    fs::path resolve(const char* name) const {
        std::string n = name ? name : "";
        if (size_t twice = n.find("//"); twice != std::string::npos) n = n.substr(twice + 1);
        fs::path p(n);
        if (p.is_relative()) p = folder_ / p;
        return p.lexically_normal();
    }
    static std::string key(const fs::path& p) {
        std::error_code ec;
        fs::path c = fs::weakly_canonical(p, ec);
        return ec ? p.string() : c.string();
    }

    fs::path folder_;
    size_t max_bytes_;
    ModelFileLog* log_;
    // Canonical path -> bytes, alive as long as the importer: its streams read them.
    std::map<std::string, std::shared_ptr<std::string>> files_;
};

}  // namespace

Assimp::IOSystem* make_model_folder_io(const fs::path& model, std::string model_bytes, size_t max_bytes,
                                       ModelFileLog* log) {
    return new ModelFolderIO(model, std::move(model_bytes), max_bytes, log);
}

}  // namespace furlab
