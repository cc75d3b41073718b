#pragma once
/// @file gl_utils.hpp
/// Small GL helpers the renderer's passes share: uniforms from Eigen types,
/// indexed draws of a DrawItem, framebuffer checks, renderbuffers, and
/// buffers that grow by doubling.
///
/// Internal to myofem::render (includes the GL headers).

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "render/draw_list.hpp"
#include "render/gl_handles.hpp"

namespace myofem::render {

/// Texture units the passes bind their samplers to.
inline constexpr GLint shadow_map_unit = 0;
inline constexpr GLint samples_unit = 1;
inline constexpr GLint contact_unit = 2;

/// glUniformMatrix4fv of a double matrix, as float (column-major, as GL wants).
void set_matrix(GLint location, const Eigen::Matrix4d& matrix);
/// glUniform3f of a vector.
void set_vector(GLint location, const Eigen::Vector3f& vector);
/// glUniform4f of a plane (a, b, c, d): a x + b y + c z + d >= 0 is kept (the shaders' u_clip_plane).
void set_plane(GLint location, const Eigen::Vector4f& plane);
/// glDrawElements of the item's run of triangles (the index buffer bound).
void draw_indexed(const DrawItem& item);
/// Throws RenderError naming `which` when the bound framebuffer is incomplete.
void check_framebuffer(const char* which);
/// A renderbuffer of `format`, multisampled when samples > 1.
GlRenderbuffer make_renderbuffer(GLenum format, int samples, int width, int height);

/// Uploads `data` into `buffer` (bound to `target`), growing it (by
/// doubling) only when too small.
/// @param[in,out] capacity_bytes the buffer's size, updated when it grows
template <typename Value>
void upload(GLenum target, const GlBuffer& buffer, std::size_t& capacity_bytes, const std::vector<Value>& data) {
  glBindBuffer(target, buffer.get());
  const std::size_t bytes = data.size() * sizeof(Value);
  if (bytes > capacity_bytes) {
    capacity_bytes = std::max(bytes, 2 * capacity_bytes);
    glBufferData(target, static_cast<GLsizeiptr>(capacity_bytes), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data.data());
}

}  // namespace myofem::render
