#pragma once
/// @file shader_program.hpp
/// A linked GLSL program built from a vertex and a fragment shader file.
///
/// Internal to myofem::render (includes the GL headers); needs a current GL
/// context for its whole life.

#include <string>

#include "render/gl_handles.hpp"

namespace myofem::render {

/// The whole text of a shader file. Throws ShaderError naming `path` when it
/// cannot be read.
std::string read_shader_source(const std::string& path);

/// A compiled and linked vertex + fragment program. Move-only.
class ShaderProgram {
 public:
  /// Reads, compiles and links the two files. Throws ShaderError naming the
  /// file (with the compiler's log) when one cannot be read or compiled, and
  /// naming both when they do not link.
  /// @param[in] vertex_path, fragment_path GLSL source files
  ShaderProgram(const std::string& vertex_path, const std::string& fragment_path);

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
