#pragma once
/// @file renderer.hpp
/// The off-screen renderer: draws a Frame into an RgbImage with OpenGL
/// (a GL 4.5 core context from OSMesa/llvmpipe, 3.3 core when 4.5 is refused).
///
/// Pipeline per frame:
///   1. validate the frame; build the arrows' geometry (arrow_mesh.hpp);
///   2. upload all vertices and indices into buffers kept between frames;
///   3. shadow pass: the surfaces and arrows into the key light's depth map
///      (an orthographic box fitted to their bounding sphere);
///   4. colour pass into a multisampled framebuffer: the ground, surfaces and
///      arrows with Blinn-Phong shading (shaders/surface.*), then the wireframe
///      (shaders/line.*);
///   5. resolve the samples with glBlitFramebuffer, read the pixels back and
///      flip them to top row first.
/// Same frame in, same bytes out, on one machine (the llvmpipe thread count
/// does not change the result).

#include <memory>
#include <string>

#include "render/frame.hpp"
#include "render/rgb_image.hpp"

namespace myofem::render {

/// Draws frames of one size. Owns its GL context: create, use and destroy a
/// Renderer on one thread. Move-only.
class Renderer {
 public:
  /// Most lights a Frame may have (shaders/surface.frag has the same constant).
  static constexpr int max_lights = 4;
  /// Edge of the square shadow map, texels.
  static constexpr int shadow_map_size = 1024;

  /// Creates the context, compiles the shaders and allocates the framebuffers.
  /// Throws std::invalid_argument for a size that is not positive or larger
  /// than GL allows or more MSAA samples than GL allows, ShaderError naming the
  /// file when a shader is missing or does not compile, RenderError for
  /// OSMesa and GL failures.
  /// @param[in] width, height image size, pixels
  /// @param[in] shader_dir folder holding surface.vert/.frag, shadow.vert/.frag and line.vert/.frag
  /// @param[in] msaa_samples samples per pixel; 0 or 1 turn multisampling off
  Renderer(int width, int height, const std::string& shader_dir, int msaa_samples = 4);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws one frame. Throws std::invalid_argument for a malformed frame
  /// (normals and positions of different sizes, a triangle index out of
  /// range, more than max_lights lights, a zero light direction, a bad
  /// camera), RenderError when GL reports an error.
  /// @param[in] frame what to draw; not kept
  /// @return width x height RGB8 pixels, top row first
  RgbImage render(const Frame& frame);

  /// As render(frame), into `image`, reusing its pixel storage when it has
  /// the right size (saves an allocation per frame).
  /// @param[out] image width x height RGB8 pixels, top row first
  void render(const Frame& frame, RgbImage& image);

  int width() const;
  int height() const;
  /// Samples per pixel in use (1: no multisampling).
  int msaa_samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace myofem::render
