#include "render/gl_handles.hpp"

#include <cstdio>

#include "render/render_error.hpp"

namespace myofem::render {

namespace {

template <typename Handle>
Handle generated(void (*generate)(GLsizei, GLuint*), const char* function) {
  GLuint name = 0;
  generate(1, &name);
  if (name == 0) throw RenderError(std::string(function) + " returned no name (no current GL context?)");
  return Handle(name);
}

}  // namespace

std::string gl_error_name(GLenum error) {
  switch (error) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    default: return "unknown GL error";
  }
}

void check_gl(const char* where) {
  const GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  // drain the other flags so the next check starts clean
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(first));
  throw RenderError("OpenGL error " + gl_error_name(first) + " (" + code + ") after " + where);
}

GlBuffer make_gl_buffer() { return generated<GlBuffer>(glGenBuffers, "glGenBuffers"); }
GlVertexArray make_gl_vertex_array() { return generated<GlVertexArray>(glGenVertexArrays, "glGenVertexArrays"); }
GlTexture make_gl_texture() { return generated<GlTexture>(glGenTextures, "glGenTextures"); }
GlRenderbuffer make_gl_renderbuffer() { return generated<GlRenderbuffer>(glGenRenderbuffers, "glGenRenderbuffers"); }
GlFramebuffer make_gl_framebuffer() { return generated<GlFramebuffer>(glGenFramebuffers, "glGenFramebuffers"); }

}  // namespace myofem::render
