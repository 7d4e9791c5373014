// gl_handles.hpp: small move-only owners of GL object names. The empty state (0)
// needs no context, so handles can be members of objects built before GL exists;
// destruction deletes the object in whatever context is current.
#pragma once

#include <epoxy/gl.h>

#include <utility>

namespace furlab::gl {

template <void (*Delete)(GLuint)>
class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint id) : id_(id) {}
    ~Handle() { reset(); }
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    GLuint get() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Delete(id_);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

namespace detail {
inline void del_buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void del_vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void del_texture(GLuint id) { glDeleteTextures(1, &id); }
inline void del_framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void del_renderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void del_shader(GLuint id) { glDeleteShader(id); }
inline void del_program(GLuint id) { glDeleteProgram(id); }
}  // namespace detail

using Buffer = Handle<detail::del_buffer>;
using VertexArray = Handle<detail::del_vertex_array>;
using Texture = Handle<detail::del_texture>;
using Framebuffer = Handle<detail::del_framebuffer>;
using Renderbuffer = Handle<detail::del_renderbuffer>;
using Shader = Handle<detail::del_shader>;
using Program = Handle<detail::del_program>;

inline Buffer make_buffer() { GLuint id = 0; glGenBuffers(1, &id); return Buffer(id); }
inline VertexArray make_vertex_array() { GLuint id = 0; glGenVertexArrays(1, &id); return VertexArray(id); }
inline Texture make_texture() { GLuint id = 0; glGenTextures(1, &id); return Texture(id); }
inline Framebuffer make_framebuffer() { GLuint id = 0; glGenFramebuffers(1, &id); return Framebuffer(id); }
inline Renderbuffer make_renderbuffer() { GLuint id = 0; glGenRenderbuffers(1, &id); return Renderbuffer(id); }

}  // namespace furlab::gl
