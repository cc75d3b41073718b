#include "render/gl_utils.hpp"

#include <cstdint>
#include <string>

#include "render/render_error.hpp"

namespace myofem::render {

void set_matrix(GLint location, const Eigen::Matrix4d& matrix) {
  const Eigen::Matrix4f single = matrix.cast<float>();  // column-major, as GL wants
  glUniformMatrix4fv(location, 1, GL_FALSE, single.data());
}

void set_vector(GLint location, const Eigen::Vector3f& vector) {
  glUniform3f(location, vector.x(), vector.y(), vector.z());
}

void set_plane(GLint location, const Eigen::Vector4f& plane) {
  glUniform4f(location, plane.x(), plane.y(), plane.z(), plane.w());
}

void draw_indexed(const DrawItem& item) {
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(item.num_indices), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(item.first_index * sizeof(std::uint32_t)));
}

void check_framebuffer(const char* which) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(std::string("OpenGL: the ") + which + " framebuffer is incomplete (status " +
                      std::to_string(status) + ")");
  }
}

GlRenderbuffer make_renderbuffer(GLenum format, int samples, int width, int height) {
  GlRenderbuffer renderbuffer = make_gl_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer.get());
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  }
  return renderbuffer;
}

}  // namespace myofem::render
