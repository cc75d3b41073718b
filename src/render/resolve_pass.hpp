#pragma once
/// @file resolve_pass.hpp
/// Resolves the multisampled surfaces and composites them over the
/// single-sampled background and ground in one pass (shaders/resolve.*): the
/// mean of each pixel's samples, premultiplied, blended over the output with
/// (ONE, ONE_MINUS_SRC_ALPHA), within the scissor rectangle only.
///
/// Internal to myofem::render.

#include <string>

#include "render/gl_handles.hpp"
#include "render/pixel_bounds.hpp"
#include "render/shader_program.hpp"

namespace myofem::render {

class ResolvePass {
 public:
  /// Compiles shaders/resolve.vert and resolve.frag from `shader_dir` for `samples` samples per pixel.
  ResolvePass(const std::string& shader_dir, int samples);

  /// Composites the samples of `multisample_color` within `rect` over `output_framebuffer`.
  /// @param[in] empty_vertex_array a vertex array without attributes (the triangle comes from gl_VertexID)
  void draw(const PixelRect& rect, GLuint output_framebuffer, GLuint multisample_color,
            GLuint empty_vertex_array) const;

 private:
  ShaderProgram m_program;
  GLint m_samples = -1;
};

}  // namespace myofem::render
