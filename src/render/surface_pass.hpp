#pragma once
/// @file surface_pass.hpp
/// The shaded surfaces: meshes and arrows with Blinn-Phong lighting by the
/// frame's directional lights, the key light shadowed through the shadow map
/// (shaders/surface.*). A program is compiled per light count and shadow
/// setting, on first use: llvmpipe runs loops with constant bounds unrolled,
/// several times faster than loops over a uniform count.
///
/// Internal to myofem::render.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string>

#include "render/draw_list.hpp"
#include "render/frame.hpp"
#include "render/frame_lights.hpp"
#include "render/renderer.hpp"
#include "render/shader_program.hpp"
#include "render/shadow_pass.hpp"

namespace myofem::render {

class SurfacePass {
 public:
  /// Reads shaders/surface.vert and surface.frag from `shader_dir` (compiled later, per variant).
  explicit SurfacePass(const std::string& shader_dir);

  /// The vertex shader's source (the ground's programs share it).
  const ShaderSource& vertex_source() const { return m_vertex; }

  /// Compiles the program for `num_lights` lights (0 .. Renderer::max_lights)
  /// and `shadow_taps` (0, 1 or num_shadow_taps), unless it exists; throws
  /// ShaderError when it does not compile.
  void prepare(int num_lights, int shadow_taps) { variant(num_lights, shadow_taps); }

  /// Draws the surface draw calls of `list` (the vertex array bound to its buffers).
  /// @param[in] clip_plane what is kept (the shaders' u_clip_plane): the surfaces above the ground
  void draw(const Frame& frame, const Eigen::Matrix4d& camera_matrix, const FrameLights& lights,
            const ShadowSetup& shadow, const DrawList& list, GLuint vertex_array, const Eigen::Vector4f& clip_plane);

 private:
  struct Uniforms {
    GLint view_projection = -1;
    GLint shadow_matrix = -1;
    GLint shadow_normal_offset = -1;
    GLint camera_position = -1;
    GLint light_to = -1;
    GLint light_radiance = -1;
    GLint shadow_map = -1;
    GLint shadow_texel = -1;
    GLint ambient = -1;
    GLint specular = -1;
    GLint clip_plane = -1;
  };
  /// A program compiled for one light count and shadow setting.
  struct Variant {
    ShaderProgram program;
    Uniforms uniforms;
  };
  Variant& variant(int num_lights, int shadow_taps);

  ShaderSource m_vertex;
  ShaderSource m_fragment;
  std::array<std::unique_ptr<Variant>, 3 * (Renderer::max_lights + 1)> m_variants;  // no, one or all taps
};

}  // namespace myofem::render
