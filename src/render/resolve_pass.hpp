#pragma once
/// @file resolve_pass.hpp
/// Resolves the multisampled surfaces and composites them over the
/// single-sampled background and ground in one pass (shaders/tiles.vert,
/// resolve.frag): the mean of each pixel's samples, premultiplied, blended
/// over the output with (ONE, ONE_MINUS_SRC_ALPHA), on the covered tiles only.
///
/// Internal to myofem::render.

#include <cstddef>
#include <string>
#include <vector>

#include "render/gl_handles.hpp"
#include "render/coverage_tiles.hpp"
#include "render/shader_program.hpp"

namespace myofem::render {

class ResolvePass {
 public:
  /// Compiles shaders/tiles.vert and resolve.frag from `shader_dir` for `samples` samples per pixel.
  ResolvePass(const std::string& shader_dir, int samples);

  /// Creates the vertex array and buffer of the tiles' rectangles.
  void create_vertex_array();

  /// Composites the samples of `multisample_color` within `runs` over `output_framebuffer`.
  void draw(const std::vector<PixelRect>& runs, int width, int height, GLuint output_framebuffer,
            GLuint multisample_color);

 private:
  ShaderProgram m_program;
  GLint m_samples = -1;
  GlVertexArray m_vertex_array;
  GlBuffer m_vertices;
  std::size_t m_vertices_capacity = 0;
  std::vector<float> m_corners;  // 6 vertices (2 floats) per rectangle
};

}  // namespace myofem::render
