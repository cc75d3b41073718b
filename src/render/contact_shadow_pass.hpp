#pragma once
/// @file contact_shadow_pass.hpp
/// A contact shadow on the ground: the casters seen from the ground plane
/// looking up, into a small height map (orthographic, over their footprint),
/// turned into an occlusion (1 - height / reach)^2 and blurred
/// (shaders/contact_blur.frag); the ground shader darkens by it. It grounds
/// whatever touches or nearly touches the floor, which the key light's
/// shadow, falling to one side, does not.
///
/// Internal to myofem::render.

#include <Eigen/Core>

#include <string>

#include "render/draw_list.hpp"
#include "render/gl_handles.hpp"
#include "render/ground_plane.hpp"
#include "render/shader_program.hpp"

namespace myofem::render {

/// What the ground shader needs of the contact shadow.
struct ContactShadowSetup {
  /// world xy -> the occlusion map's texture coordinates: (scale x, scale y, offset x, offset y)
  Eigen::Vector4f transform = Eigen::Vector4f::Zero();
  float strength = 0.0f;  ///< darkening where the occlusion is 1; 0: no contact shadow this frame
};

/// Casters within this fraction of the scene's radius above the ground shade it.
inline constexpr double contact_reach_per_radius = 0.1;

/// Where on the ground the contact shadow can fall: the xy box of the caster
/// vertices within the reach of the ground, widened by the blur (empty: none
/// comes that near).
GroundRect contact_footprint(const DrawList& list, float ground_height, double scene_radius);

class ContactShadowPass {
 public:
  /// Edge of the square height and occlusion maps, texels.
  static constexpr int map_size = 128;

  /// Compiles the blur passes (resolve.vert's full-screen triangle with
  /// contact_blur.frag) and the height map's depth-only program (shadow.*).
  explicit ContactShadowPass(const std::string& shader_dir);

  /// Allocates the maps and their framebuffers.
  void create_maps();

  /// Draws the height map of the casters of `list` (the vertex array bound to
  /// its buffers) above `ground_height` and blurs it; nothing (strength 0)
  /// when no caster comes within the reach of the ground. Leaves the last
  /// framebuffer bound and changes the viewport.
  /// @param[in] scene_radius the casters' bounding radius, cm
  ContactShadowSetup draw(const DrawList& list, float ground_height, double scene_radius, GLuint vertex_array,
                          GLuint empty_vertex_array);

  /// Binds the occlusion map to GL_TEXTURE_2D of the active unit.
  void bind_map() const;

 private:
  ShaderProgram m_height_program;
  GLint m_height_matrix = -1;
  ShaderProgram m_blur_x;
  ShaderProgram m_blur_y;
  GlTexture m_height;
  GlFramebuffer m_height_framebuffer;
  GlTexture m_blurred_x;
  GlFramebuffer m_blurred_x_framebuffer;
  GlTexture m_occlusion;
  GlFramebuffer m_occlusion_framebuffer;
};

}  // namespace myofem::render
