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

// the source with `defines` after its #version directive (the first line
// that starts with it, so that comments may mention it), followed by a #line
// directive so that the compiler's line numbers still match the file
std::string specialised(const ShaderSource& source, const std::string& defines) {
  if (defines.empty()) return source.text;
  const std::string& text = source.text;
  std::size_t line_start = 0;
  int line_number = 1;
  while (line_start < text.size()) {
    std::size_t line_end = text.find('\n', line_start);
    if (line_end == std::string::npos) line_end = text.size();
    const std::size_t first = text.find_first_not_of(" \t", line_start);
    if (first < line_end && text.compare(first, 8, "#version") == 0) {
      const std::string head = text.substr(0, line_end) + "\n";
      const std::string tail = line_end < text.size() ? text.substr(line_end + 1) : std::string();
      return head + defines + "#line " + std::to_string(line_number + 1) + "\n" + tail;
    }
    line_start = line_end + 1;
    ++line_number;
  }
  throw ShaderError(source.path, "no #version directive");
}

GlShader compile_shader(GLenum stage, const ShaderSource& source, const std::string& defines) {
  const std::string text = specialised(source, defines);
  GlShader shader(glCreateShader(stage));
  if (!shader) throw ShaderError(source.path, "glCreateShader failed");
  const char* pointer = text.c_str();
  const auto length = static_cast<GLint>(text.size());
  glShaderSource(shader.get(), 1, &pointer, &length);
  glCompileShader(shader.get());
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &compiled);
  if (compiled != GL_TRUE) {
    std::string what = "compile failed";
    if (!defines.empty()) what += " (with " + defines.substr(0, defines.size() - 1) + ")";
    throw ShaderError(source.path, what + ":\n" + shader_log(shader.get()));
  }
  return shader;
}

}  // namespace

ShaderSource load_shader_source(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ShaderError(path, "cannot read shader file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ShaderError(path, "cannot read shader file");
  return {path, text.str()};
}

ShaderProgram::ShaderProgram(const std::string& vertex_path, const std::string& fragment_path)
    : ShaderProgram(load_shader_source(vertex_path), load_shader_source(fragment_path)) {}

ShaderProgram::ShaderProgram(const ShaderSource& vertex, const ShaderSource& fragment, const std::string& defines) {
  const GlShader vertex_shader = compile_shader(GL_VERTEX_SHADER, vertex, defines);
  const GlShader fragment_shader = compile_shader(GL_FRAGMENT_SHADER, fragment, defines);
  const std::string both = vertex.path + " + " + fragment.path;
  m_program = GlProgram(glCreateProgram());
  if (!m_program) throw ShaderError(both, "glCreateProgram failed");
  glAttachShader(m_program.get(), vertex_shader.get());
  glAttachShader(m_program.get(), fragment_shader.get());
  glLinkProgram(m_program.get());
  GLint linked = GL_FALSE;
  glGetProgramiv(m_program.get(), GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) throw ShaderError(both, "link failed:\n" + program_log(m_program.get()));
  // the program keeps the compiled code; the shader objects can go
  glDetachShader(m_program.get(), vertex_shader.get());
  glDetachShader(m_program.get(), fragment_shader.get());
  check_gl(("building the program " + both).c_str());
}

void ShaderProgram::use() const { glUseProgram(m_program.get()); }

GLint ShaderProgram::uniform_location(const char* name) const { return glGetUniformLocation(m_program.get(), name); }

}  // namespace myofem::render
