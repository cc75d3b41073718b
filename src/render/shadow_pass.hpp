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

/// Depth-compare taps per shadowed pixel (the shaders' NUM_SHADOW_TAPS when shadowed).
inline constexpr int num_shadow_taps = 4;

/// What the colour pass needs of the shadow pass.
struct ShadowSetup {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  ///< world -> shadow map texture coordinates
  float normal_offset = 0.0f;                            ///< cm
  int num_taps = 0;                                      ///< 0: no shadow this frame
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
