#pragma once
/// @file render_error.hpp
/// Errors of the renderer. A GL or OSMesa failure (no context, an incomplete
/// framebuffer, a GL error after a call) throws RenderError; a shader that
/// cannot be read, compiled or linked throws ShaderError, which names the file.
/// Both are std::runtime_error, so `main` reports them and exits 1. Output
/// files that cannot be written throw myofem::InputError naming the path, as
/// every other output of myofem does.

#include <stdexcept>
#include <string>

namespace myofem::render {

/// OSMesa or OpenGL failed.
class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& what) : std::runtime_error(what) {}
};

/// A GLSL file that cannot be read, compiled or linked. what() is
/// "<file>: <what>", with the GLSL compiler's log when there is one.
class ShaderError : public RenderError {
 public:
  ShaderError(const std::string& file, const std::string& what) : RenderError(file + ": " + what), m_file(file) {}

  /// The shader file (for a link error, the vertex and fragment files joined by " + ").
  const std::string& file() const { return m_file; }

 private:
  std::string m_file;
};

}  // namespace myofem::render
