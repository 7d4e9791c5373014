// shell_capture.hpp: where the real shell.vert puts every vertex of a mesh on every
// layer 0..shells, read back with transform feedback (rasterisation off): what the
// GL tests of the strands' shape (the wind's, the lag's and the comb's arcs) measure.
// A test helper, not a test; it fails the calling test where the program does not build.
#pragma once

#include "renderer/gpu_mesh.hpp"
#include "renderer/render_target.hpp"
#include "renderer/shader_program.hpp"
#include "renderer/uniform_blocks.hpp"
#include "tests/gl/gl_environment.hpp"

#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace furlab::test {

// Layer k of vertex v is element k * vertices + v. Empty when it could not be captured.
inline std::vector<glm::vec4> capture_shells(GpuMesh& mesh, const Look& p, const FrameValues& frame = {},
                                             const CoatValues& coat = {}, double time = 0.0) {
    namespace fs = std::filesystem;
    const fs::path frag = fs::temp_directory_path() / ("furlab-tf-" + std::to_string(::getpid()) + ".frag");
    std::ofstream(frag) << "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    // A draw needs a complete framebuffer even with rasterisation off, and the
    // headless context has none of its own.
    RenderTarget fb;
    std::string err;
    EXPECT_TRUE(fb.create(4, 4, err)) << err;
    fb.bind();
    std::vector<ShaderDiagnostic> diags;
    ShaderProgram prog = ShaderProgram::from_files(renderer().shader_dir() / "shell.vert", frag, diags, {"gl_Position"},
                                                   variant_defines(p));
    fs::remove(frag);
    EXPECT_TRUE(prog) << (diags.empty() ? "" : diags[0].to_string());
    if (!prog) return {};
    prepare_program(prog);
    UniformBlocks blocks;
    blocks.upload_frame(prog.block(kFrameBlock), p, frame);
    blocks.add_coat(prog.block(kCoatBlock), p, coat);
    blocks.upload_coats();
    glUseProgram(prog.id());
    glUniform1i(prog.uniform("u_pass"), 1);
    glUniform1i(prog.uniform("u_first_layer"), 0);
    glUniform1f(prog.uniform("u_time"), static_cast<float>(time));
    const size_t nverts = mesh.mesh().vertices.size();
    const int layers = p.view.shells + 1;
    gl::Buffer out = gl::make_buffer();
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, out.get());
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(nverts * layers * 16), nullptr, GL_STATIC_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, out.get());
    glEnable(GL_RASTERIZER_DISCARD);
    glBindVertexArray(mesh.vertex_array());
    GLuint query = 0;
    glGenQueries(1, &query);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, query);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArraysInstanced(GL_POINTS, 0, static_cast<GLsizei>(nverts), layers);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    GLuint written = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &written);
    glDeleteQueries(1, &query);
    glDisable(GL_RASTERIZER_DISCARD);
    EXPECT_EQ(written, nverts * layers) << "GL error " << glGetError();
    if (written != nverts * layers) return {};
    std::vector<glm::vec4> pos(nverts * layers);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(pos.size() * 16), pos.data());
    glUseProgram(0);
    return pos;
}

}  // namespace furlab::test
