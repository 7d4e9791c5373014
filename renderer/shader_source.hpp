// shader_source.hpp: reads a GLSL file and expands `#include "file"` lines (relative
// to the including file), so passes share one copy of the fur function, noise, wind
// and lighting. A line map records where every line of the expanded text came from,
// so the driver's messages name the file and line the artist edits, through any
// include. (A map, not `#line` directives: Mesa ignores their source-string number.)
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

struct SourceLine {
    int file = 0;  // index into ShaderSource::files
    int line = 0;  // 1-based line in that file
};

struct ShaderSource {
    std::string text;                // what the driver compiles
    std::vector<std::string> files;  // files[0] is the one loaded, then its includes
    std::vector<SourceLine> lines;   // lines[i]: origin of line i + 1 of `text`

    // Inserts `block` (whole lines) after the first line (#version must stay first),
    // mapping the new lines to that first line.
    void insert_after_first_line(const std::string& block);
};

// nullopt with `error` ("file:line: ...") when a file is missing, an include is
// malformed, or includes nest too deep (a cycle).
std::optional<ShaderSource> load_shader_source(const std::filesystem::path& path, std::string& error);

}  // namespace furlab
