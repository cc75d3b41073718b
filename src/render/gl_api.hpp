#pragma once
/// @file gl_api.hpp
/// The one place that includes the OpenGL and OSMesa headers, and the one
/// list of the GL and OSMesa entry points myofem uses. myofem does not link
/// libOSMesa: its load alone costs every process ~60 ms (it pulls in
/// libLLVM), and most commands never draw. osmesa_library.cpp opens it with
/// dlopen when the first OsMesaContext is made and fills gl_entry_points; the
/// #defines below then turn every `glFoo(...)` into a call through that table,
/// as glad does. The prototypes stay declared, so a GL call missing from the
/// list fails to link instead of silently reaching some other GL.
///
/// Never load libGL: its entry points have no OSMesa context current and
/// silently do nothing (the table takes libOSMesa's own, whatever else is loaded).
///
/// libOSMesa (Mesa 22.3) exports the entry points up to GL 4.4 but not the
/// GL 4.5 ones (glCreateBuffers, glNamedBufferData, glBindTextureUnit and
/// glClipControl are missing: they would be reached only through
/// OSMesaGetProcAddress), so the renderer uses only GL 3.3 core calls; the
/// same code then also runs on a 3.3 core context.
///
/// Internal to myofem::render: public headers do not include it.

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <string>

/// Every GL and OSMesa function myofem calls (OSMesaGetProcAddress aside: the
/// loader calls it itself). Adding one: add it here and add its #define below
/// (a static_assert at the end checks the two agree).
#define MYOFEM_GL_ENTRY_POINTS(X) \
  X(glActiveTexture) \
  X(glAttachShader) \
  X(glBindBuffer) \
  X(glBindFramebuffer) \
  X(glBindRenderbuffer) \
  X(glBindTexture) \
  X(glBindVertexArray) \
  X(glBlendEquation) \
  X(glBlendFunc) \
  X(glBufferData) \
  X(glBufferSubData) \
  X(glCheckFramebufferStatus) \
  X(glClear) \
  X(glClearColor) \
  X(glCompileShader) \
  X(glCreateProgram) \
  X(glCreateShader) \
  X(glCullFace) \
  X(glDeleteBuffers) \
  X(glDeleteFramebuffers) \
  X(glDeleteProgram) \
  X(glDeleteRenderbuffers) \
  X(glDeleteShader) \
  X(glDeleteTextures) \
  X(glDeleteVertexArrays) \
  X(glDepthFunc) \
  X(glDepthMask) \
  X(glDetachShader) \
  X(glDisable) \
  X(glDrawArrays) \
  X(glDrawBuffer) \
  X(glDrawElements) \
  X(glEnable) \
  X(glEnableVertexAttribArray) \
  X(glFramebufferRenderbuffer) \
  X(glFramebufferTexture2D) \
  X(glFrontFace) \
  X(glGenBuffers) \
  X(glGenFramebuffers) \
  X(glGenRenderbuffers) \
  X(glGenTextures) \
  X(glGenVertexArrays) \
  X(glGetError) \
  X(glGetIntegerv) \
  X(glGetProgramInfoLog) \
  X(glGetProgramiv) \
  X(glGetShaderInfoLog) \
  X(glGetShaderiv) \
  X(glGetString) \
  X(glGetUniformLocation) \
  X(glLinkProgram) \
  X(glPixelStorei) \
  X(glPolygonOffset) \
  X(glReadBuffer) \
  X(glReadPixels) \
  X(glRenderbufferStorage) \
  X(glRenderbufferStorageMultisample) \
  X(glScissor) \
  X(glShaderSource) \
  X(glTexImage2D) \
  X(glTexImage2DMultisample) \
  X(glTexParameterfv) \
  X(glTexParameteri) \
  X(glUniform1f) \
  X(glUniform1i) \
  X(glUniform2f) \
  X(glUniform3f) \
  X(glUniform3fv) \
  X(glUniform4f) \
  X(glUniformMatrix4fv) \
  X(glUseProgram) \
  X(glVertexAttribPointer) \
  X(glViewport) \
  X(OSMesaCreateContextAttribs) \
  X(OSMesaDestroyContext) \
  X(OSMesaGetCurrentContext) \
  X(OSMesaMakeCurrent)

namespace myofem::render {

/// A pointer per entry point, null until load_osmesa() has filled them.
struct GlEntryPoints {
#define MYOFEM_GL_MEMBER(name) decltype(&::name) name = nullptr;
  MYOFEM_GL_ENTRY_POINTS(MYOFEM_GL_MEMBER)
#undef MYOFEM_GL_MEMBER

  /// Sets every pointer to lookup("glFoo") (a `void (*)()`); returns the
  /// name of the first one it gives null for, else nullptr. Defined here,
  /// before the #defines, where the names still mean the functions.
  template <typename Lookup>
  const char* resolve(Lookup lookup) {
#define MYOFEM_GL_RESOLVE(name)                             \
  name = reinterpret_cast<decltype(name)>(lookup(#name)); \
  if (name == nullptr) return #name;
    MYOFEM_GL_ENTRY_POINTS(MYOFEM_GL_RESOLVE)
#undef MYOFEM_GL_RESOLVE
    return nullptr;
  }
};

/// The table the #defines call through (defined in osmesa_library.cpp).
extern GlEntryPoints gl_entry_points;

}  // namespace myofem::render

#define glActiveTexture ::myofem::render::gl_entry_points.glActiveTexture
#define glAttachShader ::myofem::render::gl_entry_points.glAttachShader
#define glBindBuffer ::myofem::render::gl_entry_points.glBindBuffer
#define glBindFramebuffer ::myofem::render::gl_entry_points.glBindFramebuffer
#define glBindRenderbuffer ::myofem::render::gl_entry_points.glBindRenderbuffer
#define glBindTexture ::myofem::render::gl_entry_points.glBindTexture
#define glBindVertexArray ::myofem::render::gl_entry_points.glBindVertexArray
#define glBlendEquation ::myofem::render::gl_entry_points.glBlendEquation
#define glBlendFunc ::myofem::render::gl_entry_points.glBlendFunc
#define glBufferData ::myofem::render::gl_entry_points.glBufferData
#define glBufferSubData ::myofem::render::gl_entry_points.glBufferSubData
#define glCheckFramebufferStatus ::myofem::render::gl_entry_points.glCheckFramebufferStatus
#define glClear ::myofem::render::gl_entry_points.glClear
#define glClearColor ::myofem::render::gl_entry_points.glClearColor
#define glCompileShader ::myofem::render::gl_entry_points.glCompileShader
#define glCreateProgram ::myofem::render::gl_entry_points.glCreateProgram
#define glCreateShader ::myofem::render::gl_entry_points.glCreateShader
#define glCullFace ::myofem::render::gl_entry_points.glCullFace
#define glDeleteBuffers ::myofem::render::gl_entry_points.glDeleteBuffers
#define glDeleteFramebuffers ::myofem::render::gl_entry_points.glDeleteFramebuffers
#define glDeleteProgram ::myofem::render::gl_entry_points.glDeleteProgram
#define glDeleteRenderbuffers ::myofem::render::gl_entry_points.glDeleteRenderbuffers
#define glDeleteShader ::myofem::render::gl_entry_points.glDeleteShader
#define glDeleteTextures ::myofem::render::gl_entry_points.glDeleteTextures
#define glDeleteVertexArrays ::myofem::render::gl_entry_points.glDeleteVertexArrays
#define glDepthFunc ::myofem::render::gl_entry_points.glDepthFunc
#define glDepthMask ::myofem::render::gl_entry_points.glDepthMask
#define glDetachShader ::myofem::render::gl_entry_points.glDetachShader
#define glDisable ::myofem::render::gl_entry_points.glDisable
#define glDrawArrays ::myofem::render::gl_entry_points.glDrawArrays
#define glDrawBuffer ::myofem::render::gl_entry_points.glDrawBuffer
#define glDrawElements ::myofem::render::gl_entry_points.glDrawElements
#define glEnable ::myofem::render::gl_entry_points.glEnable
#define glEnableVertexAttribArray ::myofem::render::gl_entry_points.glEnableVertexAttribArray
#define glFramebufferRenderbuffer ::myofem::render::gl_entry_points.glFramebufferRenderbuffer
#define glFramebufferTexture2D ::myofem::render::gl_entry_points.glFramebufferTexture2D
#define glFrontFace ::myofem::render::gl_entry_points.glFrontFace
#define glGenBuffers ::myofem::render::gl_entry_points.glGenBuffers
#define glGenFramebuffers ::myofem::render::gl_entry_points.glGenFramebuffers
#define glGenRenderbuffers ::myofem::render::gl_entry_points.glGenRenderbuffers
#define glGenTextures ::myofem::render::gl_entry_points.glGenTextures
#define glGenVertexArrays ::myofem::render::gl_entry_points.glGenVertexArrays
#define glGetError ::myofem::render::gl_entry_points.glGetError
#define glGetIntegerv ::myofem::render::gl_entry_points.glGetIntegerv
#define glGetProgramInfoLog ::myofem::render::gl_entry_points.glGetProgramInfoLog
#define glGetProgramiv ::myofem::render::gl_entry_points.glGetProgramiv
#define glGetShaderInfoLog ::myofem::render::gl_entry_points.glGetShaderInfoLog
#define glGetShaderiv ::myofem::render::gl_entry_points.glGetShaderiv
#define glGetString ::myofem::render::gl_entry_points.glGetString
#define glGetUniformLocation ::myofem::render::gl_entry_points.glGetUniformLocation
#define glLinkProgram ::myofem::render::gl_entry_points.glLinkProgram
#define glPixelStorei ::myofem::render::gl_entry_points.glPixelStorei
#define glPolygonOffset ::myofem::render::gl_entry_points.glPolygonOffset
#define glReadBuffer ::myofem::render::gl_entry_points.glReadBuffer
#define glReadPixels ::myofem::render::gl_entry_points.glReadPixels
#define glRenderbufferStorage ::myofem::render::gl_entry_points.glRenderbufferStorage
#define glRenderbufferStorageMultisample ::myofem::render::gl_entry_points.glRenderbufferStorageMultisample
#define glScissor ::myofem::render::gl_entry_points.glScissor
#define glShaderSource ::myofem::render::gl_entry_points.glShaderSource
#define glTexImage2D ::myofem::render::gl_entry_points.glTexImage2D
#define glTexImage2DMultisample ::myofem::render::gl_entry_points.glTexImage2DMultisample
#define glTexParameterfv ::myofem::render::gl_entry_points.glTexParameterfv
#define glTexParameteri ::myofem::render::gl_entry_points.glTexParameteri
#define glUniform1f ::myofem::render::gl_entry_points.glUniform1f
#define glUniform1i ::myofem::render::gl_entry_points.glUniform1i
#define glUniform2f ::myofem::render::gl_entry_points.glUniform2f
#define glUniform3f ::myofem::render::gl_entry_points.glUniform3f
#define glUniform3fv ::myofem::render::gl_entry_points.glUniform3fv
#define glUniform4f ::myofem::render::gl_entry_points.glUniform4f
#define glUniformMatrix4fv ::myofem::render::gl_entry_points.glUniformMatrix4fv
#define glUseProgram ::myofem::render::gl_entry_points.glUseProgram
#define glVertexAttribPointer ::myofem::render::gl_entry_points.glVertexAttribPointer
#define glViewport ::myofem::render::gl_entry_points.glViewport
#define OSMesaCreateContextAttribs ::myofem::render::gl_entry_points.OSMesaCreateContextAttribs
#define OSMesaDestroyContext ::myofem::render::gl_entry_points.OSMesaDestroyContext
#define OSMesaGetCurrentContext ::myofem::render::gl_entry_points.OSMesaGetCurrentContext
#define OSMesaMakeCurrent ::myofem::render::gl_entry_points.OSMesaMakeCurrent

namespace myofem::render {

namespace gl_api_check {
constexpr bool same_text(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) ++a, ++b;
  return *a == *b;
}
#define MYOFEM_GL_TEXT(x) #x
#define MYOFEM_GL_EXPANDED_TEXT(x) MYOFEM_GL_TEXT(x)
#define MYOFEM_GL_CHECK_DEFINED(name) \
  static_assert(!same_text(#name, MYOFEM_GL_EXPANDED_TEXT(name)), #name " is listed but has no #define");
MYOFEM_GL_ENTRY_POINTS(MYOFEM_GL_CHECK_DEFINED)
#undef MYOFEM_GL_CHECK_DEFINED
#undef MYOFEM_GL_EXPANDED_TEXT
#undef MYOFEM_GL_TEXT
}  // namespace gl_api_check

/// The name of a glGetError code ("GL_INVALID_OPERATION").
std::string gl_error_name(GLenum error);

/// Throws RenderError when glGetError reports an error, naming it and `where`
/// ("OpenGL error GL_INVALID_VALUE (0x0501) after uploading vertices"). Clears
/// every pending error flag.
void check_gl(const char* where);

}  // namespace myofem::render
