#pragma once
/// @file gl_api.hpp
/// The one place that includes the OpenGL and OSMesa headers. libOSMesa
/// exports the GL entry points itself, so the prototypes are used directly
/// (no loader); never link libGL beside it, or every GL call resolves to
/// libGL's dispatch, which has no current context, and silently does nothing.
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

namespace myofem::render {

/// The name of a glGetError code ("GL_INVALID_OPERATION").
std::string gl_error_name(GLenum error);

/// Throws RenderError when glGetError reports an error, naming it and `where`
/// ("OpenGL error GL_INVALID_VALUE (0x0501) after uploading vertices"). Clears
/// every pending error flag.
void check_gl(const char* where);

}  // namespace myofem::render
