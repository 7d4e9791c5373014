// shader_source.hpp: reads a GLSL file and expands `#include "file"` lines (relative
// to the including file), so passes share one copy of the fur function, noise, wind
// and lighting. A line map records where every line of the expanded text came from,
// so the driver's messages name the file and line the artist edits, through any
// include. (A map, not `#line` directives: Mesa ignores their source-string number.)
// Includes never leave the shader folder (the folder of the file loaded): an absolute
// name, one that climbs out through "..", or a symlink that leads out is refused with
// a message that shows nothing of that file.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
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

// Why an expansion failed: the file (and the line of its #include, 0 for the file
// as a whole) and what went wrong there; a failure inside an include reads "in this
// include: <the include's own error>". Names and messages are as long as the files
// make them: diagnostic_from_source_error (shader_log.hpp) clips them for display.
struct ShaderSourceError {
    std::string file;
    int line = 0;
    std::string message;
    std::string to_string() const;  // "file:line: message" or "file: message"
};

// How one line of a shader file reads to the expansion.
struct IncludeLine {
    enum Kind { not_include, include, malformed } kind = not_include;
    std::string_view name;  // the quoted file name, for `include`
};
IncludeLine parse_include_line(std::string_view line);

// Reads a file for the expansion; nullopt with `error` ("path: reason") on failure.
using ShaderFileReader = std::function<std::optional<std::string>(const std::filesystem::path&, std::string& error)>;

// nullopt with `error` when a file is missing, an include is malformed, or includes
// nest too deep (a cycle). Files are read with read_text_file unless `read` is given
// (the fuzz target and tests expand in-memory files).
std::optional<ShaderSource> load_shader_source(const std::filesystem::path& path, ShaderSourceError& error,
                                               const ShaderFileReader& read = {});
// The same with the error as text ("file:line: ...").
std::optional<ShaderSource> load_shader_source(const std::filesystem::path& path, std::string& error);

}  // namespace furlab
