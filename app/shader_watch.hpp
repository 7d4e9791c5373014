// shader_watch.hpp: notices when the artist saves a shader file while the editor runs.
// It polls the shader folder's files (modification time and size) a few times a
// second, and reports a change only once two polls agree, so a file caught half
// written (a truncate-then-write save) is never compiled; a rename-save shows up as
// one change too.
#pragma once

#include <filesystem>
#include <map>
#include <utility>

namespace furlab {

class ShaderWatch {
public:
    explicit ShaderWatch(std::filesystem::path dir);
    // Call every frame with the current time in seconds; true once per settled change.
    bool changed(double now);

private:
    using Snapshot = std::map<std::filesystem::path, std::pair<std::filesystem::file_time_type, std::uintmax_t>>;
    Snapshot snapshot() const;
    std::filesystem::path dir_;
    Snapshot last_, pending_;
    bool waiting_ = false;
    double next_poll_ = 0.0;
};

}  // namespace furlab
