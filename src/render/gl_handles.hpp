#pragma once
/// @file gl_handles.hpp
/// Move-only RAII owners of OpenGL object names (buffers, vertex arrays,
/// textures, renderbuffers, framebuffers, shaders, programs). The GL context
/// that created an object must be current on this thread when its handle is
/// destroyed: the owner of the handles (the Renderer) makes its context
/// current before they go.
///
/// Internal to myofem::render.

#include <utility>

#include "render/gl_api.hpp"

namespace myofem::render {

/// Owner of one GL object name; Traits::destroy(name) deletes it. A moved-from
/// handle is empty (name 0, which GL ignores).
template <typename Traits>
class GlHandle {
 public:
  GlHandle() = default;
  /// Takes ownership of `name` (0: empty).
  explicit GlHandle(GLuint name) noexcept : m_name(name) {}
  ~GlHandle() { reset(); }
  GlHandle(GlHandle&& other) noexcept : m_name(std::exchange(other.m_name, 0u)) {}
  GlHandle& operator=(GlHandle&& other) noexcept {
    if (this != &other) {
      reset();
      m_name = std::exchange(other.m_name, 0u);
    }
    return *this;
  }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;

  /// The name, still owned by this handle.
  GLuint get() const noexcept { return m_name; }
  explicit operator bool() const noexcept { return m_name != 0; }
  /// Deletes the object now (no-op when empty).
  void reset() noexcept {
    if (m_name != 0) Traits::destroy(m_name);
    m_name = 0;
  }

 private:
  GLuint m_name = 0;
};

struct GlBufferTraits {
  static void destroy(GLuint name) { glDeleteBuffers(1, &name); }
};
struct GlVertexArrayTraits {
  static void destroy(GLuint name) { glDeleteVertexArrays(1, &name); }
};
struct GlTextureTraits {
  static void destroy(GLuint name) { glDeleteTextures(1, &name); }
};
struct GlRenderbufferTraits {
  static void destroy(GLuint name) { glDeleteRenderbuffers(1, &name); }
};
struct GlFramebufferTraits {
  static void destroy(GLuint name) { glDeleteFramebuffers(1, &name); }
};
struct GlShaderTraits {
  static void destroy(GLuint name) { glDeleteShader(name); }
};
struct GlProgramTraits {
  static void destroy(GLuint name) { glDeleteProgram(name); }
};

using GlBuffer = GlHandle<GlBufferTraits>;
using GlVertexArray = GlHandle<GlVertexArrayTraits>;
using GlTexture = GlHandle<GlTextureTraits>;
using GlRenderbuffer = GlHandle<GlRenderbufferTraits>;
using GlFramebuffer = GlHandle<GlFramebufferTraits>;
using GlShader = GlHandle<GlShaderTraits>;
using GlProgram = GlHandle<GlProgramTraits>;

/// New, empty objects (glGen*); throw RenderError when GL returns no name.
GlBuffer make_gl_buffer();
GlVertexArray make_gl_vertex_array();
GlTexture make_gl_texture();
GlRenderbuffer make_gl_renderbuffer();
GlFramebuffer make_gl_framebuffer();

}  // namespace myofem::render
