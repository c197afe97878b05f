// SPDX-License-Identifier: MIT
#pragma once
// RAII wrappers for GL objects: move-only, empty after a move, deleted on destruction. Each object can be
// labelled for KHR_debug messages and debuggers. All creation uses DSA (glCreate*).
#include "renderer/gl/gl.h"

#include <string_view>
#include <utility>

namespace relief::renderer::gl {

template <class Traits>
class Object {
public:
    Object() = default;  ///< empty: owns nothing (deferred creation)
    explicit Object(GLuint id) : id_(id) {}
    ~Object() { reset(); }
    Object(Object&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    Object& operator=(Object&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    GLuint release() { return std::exchange(id_, 0); }
    void reset() {
        if (id_) Traits::destroy(id_);
        id_ = 0;
    }
    void label(std::string_view name) const {
        if (id_) glObjectLabel(Traits::kLabelType, id_, GLsizei(name.size()), name.data());
    }

private:
    GLuint id_ = 0;
};

struct BufferTraits {
    static constexpr GLenum kLabelType = GL_BUFFER;
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
    static constexpr GLenum kLabelType = GL_VERTEX_ARRAY;
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct TextureTraits {
    static constexpr GLenum kLabelType = GL_TEXTURE;
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct FramebufferTraits {
    static constexpr GLenum kLabelType = GL_FRAMEBUFFER;
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct RenderbufferTraits {
    static constexpr GLenum kLabelType = GL_RENDERBUFFER;
    static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct ProgramTraits {
    static constexpr GLenum kLabelType = GL_PROGRAM;
    static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct ShaderTraits {
    static constexpr GLenum kLabelType = GL_SHADER;
    static void destroy(GLuint id) { glDeleteShader(id); }
};
struct QueryTraits {
    static constexpr GLenum kLabelType = GL_QUERY;
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

using Buffer = Object<BufferTraits>;
using VertexArray = Object<VertexArrayTraits>;
using Texture = Object<TextureTraits>;
using Framebuffer = Object<FramebufferTraits>;
using Renderbuffer = Object<RenderbufferTraits>;
using Program = Object<ProgramTraits>;
using Shader = Object<ShaderTraits>;
using Query = Object<QueryTraits>;

inline Buffer create_buffer(std::string_view label) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    Buffer b(id);
    b.label(label);
    return b;
}
inline VertexArray create_vertex_array(std::string_view label) {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    VertexArray v(id);
    v.label(label);
    return v;
}
inline Texture create_texture(GLenum target, std::string_view label) {
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    Texture t(id);
    t.label(label);
    return t;
}
inline Framebuffer create_framebuffer(std::string_view label) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    Framebuffer f(id);
    f.label(label);
    return f;
}
inline Query create_query(GLenum target) {
    GLuint id = 0;
    glCreateQueries(target, 1, &id);
    return Query(id);
}

}  // namespace relief::renderer::gl
