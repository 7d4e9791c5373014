// shader_program.hpp: compiles and links a GL program from shader files and turns
// the driver's info log into `file:line: message` diagnostics that point at the file
// the artist edits. A failed build returns no program; the caller keeps its old one.
#pragma once

#include "renderer/block_layout.hpp"
#include "renderer/gl_handles.hpp"
#include "renderer/shader_diagnostic.hpp"
#include "renderer/shader_log.hpp"  // parse_info_log

#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace furlab {

class ShaderProgram {
public:
    ShaderProgram() = default;
    GLuint id() const { return program_.get(); }
    explicit operator bool() const { return static_cast<bool>(program_); }
    // Uniform location by name, cached; -1 when the program has no such active uniform.
    GLint uniform(std::string_view name) const;
    // The layout of uniform block `name`, as linked (empty when it has none), cached.
    const BlockLayout& block(const char* name) const;

    // Builds from a vertex and a fragment shader file (with their #includes). On
    // failure the returned program is empty and `diagnostics` holds at least one
    // error. `feedback` names vertex outputs to capture with transform feedback
    // (the tests read shell positions back this way). `defines` ("#define X 1\n"
    // lines) go after each stage's #version line, line numbers kept.
    static ShaderProgram from_files(const std::filesystem::path& vert, const std::filesystem::path& frag,
                                    std::vector<ShaderDiagnostic>& diagnostics,
                                    const std::vector<std::string>& feedback = {},
                                    const std::string& defines = {});

    // Whether this program was built from exactly what these files (with their
    // #includes) and defines give now: a reload keeps such a program instead of
    // compiling it again (on llvmpipe a new program also costs its first draw).
    bool built_from(const std::filesystem::path& vert, const std::filesystem::path& frag,
                    const std::string& defines = {}) const;

private:
    gl::Program program_;
    std::string source_key_;  // both stages' final text
    mutable std::unordered_map<std::string, GLint> locations_;
    mutable std::unordered_map<std::string, BlockLayout> blocks_;
};

}  // namespace furlab
