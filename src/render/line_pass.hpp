#pragma once
/// @file line_pass.hpp
/// The FEM wireframe: 1-pixel segments in one flat colour (shaders/line.*),
/// drawn after the surfaces, which sit a little behind their exact depth so
/// that lines on them show.
///
/// Internal to myofem::render.

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

#include "render/frame.hpp"
#include "render/gl_handles.hpp"
#include "render/shader_program.hpp"

namespace myofem::render {

class LinePass {
 public:
  /// Compiles shaders/line.vert and line.frag from `shader_dir`.
  explicit LinePass(const std::string& shader_dir);

  /// Creates the vertex array and buffer (call with the context current).
  void create_vertex_array();

  /// Stages the frame's segments (3 floats per end point).
  void stage(const Frame& frame);
  /// The staged end points, 3 floats each.
  const std::vector<float>& points() const { return m_points; }
  /// Uploads the staged segments (when there are any).
  void upload();
  /// Draws the staged segments (when there are any).
  /// @param[in] clip_plane what is kept (the shaders' u_clip_plane): the lines above the ground
  void draw(const Frame& frame, const Eigen::Matrix4d& camera_matrix, const Eigen::Vector4f& clip_plane) const;

 private:
  ShaderProgram m_program;
  GLint m_view_projection = -1;
  GLint m_color = -1;
  GLint m_clip_plane = -1;
  GlVertexArray m_vertex_array;
  GlBuffer m_vertices;
  std::size_t m_vertices_capacity = 0;
  std::vector<float> m_points;
};

}  // namespace myofem::render
