#pragma once
/// @file shader_program.hpp
/// A linked GLSL program built from a vertex and a fragment shader file,
/// optionally specialised by #defines (the renderer compiles a variant per
/// light count and shadow setting: llvmpipe runs loops with constant bounds,
/// unrolled, far faster than loops over uniform counts and arrays).
///
/// Internal to myofem::render (includes the GL headers); needs a current GL
/// context for its whole life.

#include <string>

#include "render/gl_handles.hpp"

namespace myofem::render {

/// The text of one shader file and where it came from (for error messages).
struct ShaderSource {
  std::string path;
  std::string text;
};

/// Reads a whole shader file. Throws ShaderError naming `path` when it cannot
/// be read.
ShaderSource load_shader_source(const std::string& path);

/// A compiled and linked vertex + fragment program. Move-only.
class ShaderProgram {
 public:
  /// Reads, compiles and links the two files (see the other constructor).
  ShaderProgram(const std::string& vertex_path, const std::string& fragment_path);

  /// Compiles and links the two sources, with `defines` (lines such as
  /// "#define NUM_LIGHTS 2\n") inserted after each #version line; a #line
  /// directive keeps the compiler's line numbers those of the file. Throws
  /// ShaderError naming the file (with the compiler's log) when one does not
  /// compile, and naming both when they do not link.
  ShaderProgram(const ShaderSource& vertex, const ShaderSource& fragment, const std::string& defines = {});

  /// The GL program name, owned by this object.
  GLuint id() const { return m_program.get(); }
  /// glUseProgram(id()).
  void use() const;
  /// The location of a uniform, or -1 when the program has none of that name
  /// (the GLSL compiler drops unused uniforms; glUniform* ignores -1).
  GLint uniform_location(const char* name) const;

 private:
  GlProgram m_program;
};

}  // namespace myofem::render
