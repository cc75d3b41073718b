#pragma once
/// @file ground_pass.hpp
/// The ground plane z = ground_height (shaders/ground.frag): the part the
/// key light's shadow can reach drawn with shadow-map taps, the rest in up to
/// four strips around it without (llvmpipe runs that several times cheaper
/// per pixel), both fading into the background far from the scene so that
/// the plane shows no edge or horizon.
///
/// Internal to myofem::render.

#include <Eigen/Core>

#include "render/contact_shadow_pass.hpp"
#include "render/draw_list.hpp"
#include "render/frame.hpp"
#include "render/frame_lights.hpp"
#include "render/shader_program.hpp"
#include "render/shadow_pass.hpp"

namespace myofem::render {

class GroundPass {
 public:
  /// Compiles ground.frag (read from `ground_fragment`) with the surfaces'
  /// vertex shader, with and without shadow taps.
  GroundPass(const ShaderSource& surface_vertex, const ShaderSource& ground_fragment);

  /// Appends the ground's rectangles after the casters: the plane within the
  /// eye's far plane and the fade radius of the scene, split into the part
  /// the key light's shadow and the contact shadow may reach (a
  /// shadowed_ground draw) and the rest (open_ground draws).
  static void append(const Frame& frame, const SceneBounds& bounds, const FrameLights& lights, DrawList& list);

  /// Draws the ground's draw calls of `list` (the vertex array bound to its buffers).
  /// The contact shadow's occlusion map is bound to contact_unit.
  void draw(const Frame& frame, const Eigen::Matrix4d& camera_matrix, const SceneBounds& bounds,
            const FrameLights& lights, const ShadowSetup& shadow, const ContactShadowSetup& contact,
            const DrawList& list, GLuint vertex_array) const;

 private:
  struct Uniforms {
    GLint view_projection = -1;
    GLint shadow_matrix = -1;
    GLint shadow_normal_offset = -1;
    GLint shadow_map = -1;
    GLint shadow_texel = -1;
    GLint lit_color = -1;
    GLint shadowed_color = -1;
    GLint fade = -1;
    GLint background = -1;
    GLint contact = -1;
    GLint contact_transform = -1;
    GLint contact_strength = -1;
    GLint clip_plane = -1;
  };
  /// A ground program, with shadow taps (0, 1 or num_shadow_taps) and the contact shadow or not.
  struct Variant {
    Variant(const ShaderSource& vertex, const ShaderSource& fragment, int num_taps, bool contact);
    ShaderProgram program;
    Uniforms uniforms;
  };
  Variant m_open;          // no shadow of either kind reaches it
  Variant m_reach_untapped;  // the reach without a key light: the contact shadow alone
  Variant m_reach_single;  // one tap
  Variant m_reach;         // num_shadow_taps
};

}  // namespace myofem::render
