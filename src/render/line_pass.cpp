#include "render/line_pass.hpp"

#include <algorithm>
#include <limits>

#include "render/gl_utils.hpp"

namespace myofem::render {

LinePass::LinePass(const std::string& shader_dir)
    : m_program(shader_dir + "/line.vert", shader_dir + "/line.frag"),
      m_view_projection(m_program.uniform_location("u_view_projection")),
      m_color(m_program.uniform_location("u_color")),
      m_clip_plane(m_program.uniform_location("u_clip_plane")) {}

void LinePass::create_vertex_array() {
  m_vertex_array = make_gl_vertex_array();
  m_vertices = make_gl_buffer();
  glBindVertexArray(m_vertex_array.get());
  glBindBuffer(GL_ARRAY_BUFFER, m_vertices.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
}

void LinePass::stage(const Frame& frame) {
  m_points.clear();
  for (const auto& [start, end] : frame.wireframe_lines)
    m_points.insert(m_points.end(), {start.x(), start.y(), start.z(), end.x(), end.y(), end.z()});
}

void LinePass::upload() {
  if (!m_points.empty()) render::upload(GL_ARRAY_BUFFER, m_vertices, m_vertices_capacity, m_points);
}

void LinePass::draw(const Frame& frame, const Eigen::Matrix4d& camera_matrix, const Eigen::Vector4f& clip_plane) const {
  if (m_points.empty()) return;
  m_program.use();
  set_matrix(m_view_projection, camera_matrix);
  set_plane(m_clip_plane, clip_plane);
  set_vector(m_color, frame.wireframe_color);
  glBindVertexArray(m_vertex_array.get());
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(m_points.size() / 3));
}

}  // namespace myofem::render
