#include "render/shader_program.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "render/render_error.hpp"

namespace myofem::render {

namespace {

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return "(no log)";
  std::vector<char> log(static_cast<std::size_t>(length), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return std::string(log.data());
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return "(no log)";
  std::vector<char> log(static_cast<std::size_t>(length), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return std::string(log.data());
}

GlShader compile_shader(GLenum stage, const std::string& path) {
  const std::string source = read_shader_source(path);
  GlShader shader(glCreateShader(stage));
  if (!shader) throw ShaderError(path, "glCreateShader failed");
  const char* text = source.c_str();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader.get(), 1, &text, &length);
  glCompileShader(shader.get());
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &compiled);
  if (compiled != GL_TRUE) throw ShaderError(path, "compile failed:\n" + shader_log(shader.get()));
  return shader;
}

}  // namespace

std::string read_shader_source(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ShaderError(path, "cannot read shader file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ShaderError(path, "cannot read shader file");
  return text.str();
}

ShaderProgram::ShaderProgram(const std::string& vertex_path, const std::string& fragment_path) {
  const GlShader vertex = compile_shader(GL_VERTEX_SHADER, vertex_path);
  const GlShader fragment = compile_shader(GL_FRAGMENT_SHADER, fragment_path);
  m_program = GlProgram(glCreateProgram());
  if (!m_program) throw ShaderError(vertex_path + " + " + fragment_path, "glCreateProgram failed");
  glAttachShader(m_program.get(), vertex.get());
  glAttachShader(m_program.get(), fragment.get());
  glLinkProgram(m_program.get());
  GLint linked = GL_FALSE;
  glGetProgramiv(m_program.get(), GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    throw ShaderError(vertex_path + " + " + fragment_path, "link failed:\n" + program_log(m_program.get()));
  }
  // the program keeps the compiled code; the shader objects can go
  glDetachShader(m_program.get(), vertex.get());
  glDetachShader(m_program.get(), fragment.get());
  check_gl(("building the program from " + vertex_path).c_str());
}

void ShaderProgram::use() const { glUseProgram(m_program.get()); }

GLint ShaderProgram::uniform_location(const char* name) const { return glGetUniformLocation(m_program.get(), name); }

}  // namespace myofem::render
