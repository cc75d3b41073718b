#pragma once
/// @file renderer.hpp
/// The off-screen renderer: draws a Frame into an RgbImage with OpenGL
/// (a GL 4.5 core context from OSMesa/llvmpipe, 3.3 core when 4.5 is refused).
///
/// Pipeline per frame:
///   1. validate the frame; build the arrows' geometry (arrow_mesh.hpp), with
///      as many facets as their size on screen needs;
///   2. upload all vertices and indices into buffers kept between frames;
///   3. shadow pass: the surfaces and arrows into the key light's depth map
///      (an orthographic box fitted to their bounding sphere);
///   4. the background and the ground, single-sampled (shaders/ground.frag:
///      shadow taps only where the key light's shadow can fall, and a fade
///      into the background far away, so the plane shows no edge); when
///      anything, or the eye, is below the ground, it is drawn in step 5
///      instead, with depth test, so that it hides what is under it;
///   5. the surfaces and arrows (shaders/surface.*: Blinn-Phong, shadowed key
///      light, back faces culled) and the wireframe (shaders/line.*) into a
///      multisampled framebuffer, within the pixels they can cover;
///   6. resolve: the mean of the samples composited over the ground
///      (shaders/resolve.*); read back and flip to top row first.
/// Same frame in, same bytes out, on one machine (also for any llvmpipe
/// thread count: LP_NUM_THREADS is left as the user set it).

#include <memory>
#include <string>

#include "render/frame.hpp"
#include "render/rgb_image.hpp"

namespace myofem::render {

/// Draws frames of one size. Owns its GL context: create, use and destroy a
/// Renderer on one thread. Move-only.
class Renderer {
 public:
  /// Most lights a Frame may have (surface.frag is compiled for 0 .. max_lights).
  static constexpr int max_lights = 4;
  /// Edge of the square shadow map, texels (it spans the casters' bounding sphere).
  static constexpr int shadow_map_size = 1024;

  /// Creates the context, reads the shaders, compiles them for the default
  /// lights (variants for other light counts compile at their first frame)
  /// and allocates the framebuffers.
  /// Throws std::invalid_argument for a size that is not positive or larger
  /// than GL allows or more MSAA samples than GL allows, ShaderError naming the
  /// file when a shader is missing or does not compile, RenderError for
  /// OSMesa and GL failures.
  /// @param[in] width, height image size, pixels
  /// @param[in] shader_dir folder holding surface.vert/.frag, ground.frag, shadow.vert/.frag,
  ///            line.vert/.frag and resolve.vert/.frag (the project's shaders/)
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

  /// Image size, pixels (not on a moved-from renderer).
  int width() const;
  int height() const;
  /// Samples per pixel in use (1: no multisampling).
  int msaa_samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace myofem::render
