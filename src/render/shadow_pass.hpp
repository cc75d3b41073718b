#pragma once
/// @file shadow_pass.hpp
/// The key light's shadow map: the casters (meshes and arrows) drawn
/// depth-only into a square map through an orthographic box fitted to their
/// bounding sphere. The colour pass samples it with percentage-closer
/// filtering (shaders/surface.frag, shaders/ground.frag).
///
/// Internal to myofem::render.

#include <Eigen/Core>

#include <cstddef>
#include <string>

#include "render/draw_list.hpp"
#include "render/frame_lights.hpp"
#include "render/gl_handles.hpp"
#include "render/shader_program.hpp"

namespace myofem::render {

/// Depth-compare taps per shadowed pixel (the shaders' NUM_SHADOW_TAPS when
/// shadowed): four bilinear taps (a smooth 3 x 3 texel filter) where a
/// shadow-map texel shows larger than single_tap_below_pixels on screen,
/// else one (a 2 x 2 filter already softer than a pixel; llvmpipe pays for
/// every tap of every shadowed pixel).
inline constexpr int num_shadow_taps = 4;
inline constexpr double single_tap_below_pixels = 2.0;

/// The taps for a frame: 1 where a texel of a shadow map of edge
/// `texel_size` (cm) seen from `distance` (cm) under `focal_pixels` spans
/// less than single_tap_below_pixels pixels, else num_shadow_taps.
int shadow_taps(double texel_size, double distance, double focal_pixels);

/// What the colour pass needs of the shadow pass.
struct ShadowSetup {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  ///< world -> shadow map texture coordinates
  float normal_offset = 0.0f;                            ///< cm
  int num_taps = 0;                                      ///< 0: no shadow this frame, else 1 or num_shadow_taps
};

class ShadowPass {
 public:
  /// Compiles shaders/shadow.vert and shadow.frag from `shader_dir`.
  explicit ShadowPass(const std::string& shader_dir);

  /// Allocates the depth texture (Renderer::shadow_map_size square) and its framebuffer.
  void create_map();

  /// Draws the casters (the first num_caster_indices indices of the bound
  /// vertex array's buffers) into the map, when the frame has a key light.
  /// Leaves the shadow framebuffer bound.
  /// @param[in] vertex_array the vertex array of the frame's triangles
  /// @param[in] clip_plane what is kept (the shaders' u_clip_plane): the casters above the ground
  ShadowSetup draw(const SceneBounds& bounds, const FrameLights& lights, GLuint vertex_array,
                   std::size_t num_caster_indices, const Eigen::Vector4f& clip_plane);

  /// Binds the depth texture to GL_TEXTURE_2D of the active unit.
  void bind_map() const;

 private:
  ShaderProgram m_program;
  GLint m_light_view_projection = -1;
  GLint m_clip_plane = -1;
  GlTexture m_depth;
  GlFramebuffer m_framebuffer;
};

}  // namespace myofem::render
