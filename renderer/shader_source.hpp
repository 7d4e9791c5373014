// shader_source.hpp: reads a GLSL file and expands `#include "file"` lines (relative
// to the including file), so passes share one copy of the fur function, noise, wind
// and lighting. Each file gets a GLSL source-string number through `#line`, so the
// driver's messages name the file and line the artist edits, through any include.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

struct ShaderSource {
    std::string text;                // what the driver compiles
    std::vector<std::string> files;  // source-string number -> file path
};

// nullopt with `error` ("file:line: ...") when a file is missing, an include is
// malformed, or includes nest too deep (a cycle).
std::optional<ShaderSource> load_shader_source(const std::filesystem::path& path, std::string& error);

}  // namespace furlab
