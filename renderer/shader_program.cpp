// shader_program.cpp: GL shader compile/link and info-log parsing (see header).
#include "renderer/shader_program.hpp"

#include "renderer/shader_log.hpp"
#include "renderer/shader_source.hpp"

#include <algorithm>

namespace furlab {
namespace {

std::string info_log(GLuint obj, bool is_program) {
    GLint len = 0;
    if (is_program) glGetProgramiv(obj, GL_INFO_LOG_LENGTH, &len);
    else glGetShaderiv(obj, GL_INFO_LOG_LENGTH, &len);
    if (len <= 1) return {};
    std::string log(static_cast<size_t>(len), '\0');
    if (is_program) glGetProgramInfoLog(obj, len, nullptr, log.data());
    else glGetShaderInfoLog(obj, len, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

gl::Shader compile(GLenum stage, const ShaderSource& src, std::vector<ShaderDiagnostic>& diags) {
    const std::string& name = src.files.front();
    gl::Shader sh(glCreateShader(stage));
    const char* text = src.text.c_str();
    glShaderSource(sh.get(), 1, &text, nullptr);
    glCompileShader(sh.get());
    GLint ok = GL_FALSE;
    glGetShaderiv(sh.get(), GL_COMPILE_STATUS, &ok);
    std::vector<ShaderDiagnostic> found = parse_info_log(info_log(sh.get(), false), src);
    if (!ok) {
        bool any_error = false;
        for (const auto& d : found) any_error |= d.severity == "error";
        if (!any_error) found.push_back(make_diagnostic(name, 0, "error", "compilation failed"));
        diags.insert(diags.end(), found.begin(), found.end());
        return {};
    }
    diags.insert(diags.end(), found.begin(), found.end());  // warnings
    return sh;
}

}  // namespace

GLint ShaderProgram::uniform(std::string_view name) const {
    auto it = locations_.find(std::string(name));
    if (it != locations_.end()) return it->second;
    GLint loc = glGetUniformLocation(program_.get(), std::string(name).c_str());
    locations_.emplace(std::string(name), loc);
    return loc;
}

const BlockLayout& ShaderProgram::block(const char* name) const {
    auto it = blocks_.find(name);
    if (it == blocks_.end()) it = blocks_.emplace(name, query_block_layout(program_.get(), name)).first;
    return it->second;
}

ShaderProgram ShaderProgram::from_files(const std::filesystem::path& vert, const std::filesystem::path& frag,
                                        std::vector<ShaderDiagnostic>& diags,
                                        const std::vector<std::string>& feedback, const std::string& defines) {
    ShaderProgram result;
    std::string err;
    auto vs_src = load_shader_source(vert, err);
    if (!vs_src) {
        diags.push_back(make_diagnostic(vert.string(), 0, "error", err));
        return result;
    }
    auto fs_src = load_shader_source(frag, err);
    if (!fs_src) {
        diags.push_back(make_diagnostic(frag.string(), 0, "error", err));
        return result;
    }
    // After the #version line, which must come first.
    vs_src->insert_after_first_line(defines);
    fs_src->insert_after_first_line(defines);
    gl::Shader vs = compile(GL_VERTEX_SHADER, *vs_src, diags);
    gl::Shader fs = compile(GL_FRAGMENT_SHADER, *fs_src, diags);
    if (!vs || !fs) return result;
    gl::Program prog(glCreateProgram());
    glAttachShader(prog.get(), vs.get());
    glAttachShader(prog.get(), fs.get());
    if (!feedback.empty()) {
        std::vector<const char*> names;
        for (const std::string& n : feedback) names.push_back(n.c_str());
        glTransformFeedbackVaryings(prog.get(), static_cast<GLsizei>(names.size()), names.data(),
                                    GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(prog.get());
    GLint ok = GL_FALSE;
    glGetProgramiv(prog.get(), GL_LINK_STATUS, &ok);
    // Shaders are flagged for deletion with the program once detached.
    glDetachShader(prog.get(), vs.get());
    glDetachShader(prog.get(), fs.get());
    if (!ok) {
        std::string log = info_log(prog.get(), true);
        diags.push_back(make_diagnostic(vert.string() + " + " + frag.string(), 0, "error", "link failed: " + log));
        return result;
    }
    result.program_ = std::move(prog);
    result.source_key_ = vs_src->text + '\x01' + fs_src->text;
    for (const std::string& n : feedback) result.source_key_ += '\x01' + n;
    return result;
}

bool ShaderProgram::built_from(const std::filesystem::path& vert, const std::filesystem::path& frag,
                               const std::string& defines) const {
    if (!program_) return false;
    std::string err;
    auto vs_src = load_shader_source(vert, err);
    auto fs_src = vs_src ? load_shader_source(frag, err) : std::nullopt;
    if (!vs_src || !fs_src) return false;
    vs_src->insert_after_first_line(defines);
    fs_src->insert_after_first_line(defines);
    return source_key_ == vs_src->text + '\x01' + fs_src->text;
}

}  // namespace furlab
