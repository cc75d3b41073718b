#include "render/surface_pass.hpp"

#include <utility>

#include "render/gl_utils.hpp"

namespace myofem::render {

SurfacePass::SurfacePass(const std::string& shader_dir)
    : m_vertex(load_shader_source(shader_dir + "/surface.vert")),
      m_fragment(load_shader_source(shader_dir + "/surface.frag")) {}

SurfacePass::Variant& SurfacePass::variant(int num_lights, int shadow_taps) {
  std::unique_ptr<Variant>& variant = m_variants[3 * num_lights + (shadow_taps == 0 ? 0 : shadow_taps == 1 ? 1 : 2)];
  if (!variant) {
    const std::string defines = "#define NUM_LIGHTS " + std::to_string(num_lights) + "\n#define NUM_SHADOW_TAPS " +
                                std::to_string(shadow_taps) + "\n";
    ShaderProgram program(m_vertex, m_fragment, defines);
    Uniforms uniforms;
    uniforms.view_projection = program.uniform_location("u_view_projection");
    uniforms.shadow_matrix = program.uniform_location("u_shadow_matrix");
    uniforms.shadow_normal_offset = program.uniform_location("u_shadow_normal_offset");
    uniforms.camera_position = program.uniform_location("u_camera_position");
    uniforms.light_to = program.uniform_location("u_light_to");
    uniforms.light_radiance = program.uniform_location("u_light_radiance");
    uniforms.shadow_map = program.uniform_location("u_shadow_map");
    uniforms.shadow_texel = program.uniform_location("u_shadow_texel");
    uniforms.ambient = program.uniform_location("u_ambient");
    uniforms.specular = program.uniform_location("u_specular");
    uniforms.clip_plane = program.uniform_location("u_clip_plane");
    variant = std::make_unique<Variant>(Variant{std::move(program), uniforms});
  }
  return *variant;
}

void SurfacePass::draw(const Frame& frame, const Eigen::Matrix4d& camera_matrix, const FrameLights& lights,
                       const ShadowSetup& shadow, const DrawList& list, GLuint vertex_array,
                       const Eigen::Vector4f& clip_plane) {
  constexpr int shadow_map_size = Renderer::shadow_map_size;
  const Variant& selected = variant(lights.num_lights, shadow.num_taps);
  const Uniforms& uniforms = selected.uniforms;
  selected.program.use();
  set_matrix(uniforms.view_projection, camera_matrix);
  set_plane(uniforms.clip_plane, clip_plane);
  set_matrix(uniforms.shadow_matrix, shadow.matrix);
  glUniform1f(uniforms.shadow_normal_offset, shadow.normal_offset);
  set_vector(uniforms.camera_position, frame.camera.eye.cast<float>());
  if (lights.num_lights > 0) {
    glUniform3fv(uniforms.light_to, lights.num_lights, lights.toward.data());
    glUniform3fv(uniforms.light_radiance, lights.num_lights, lights.radiance.data());
  }
  glUniform1i(uniforms.shadow_map, shadow_map_unit);
  glUniform2f(uniforms.shadow_texel, 1.0f / shadow_map_size, 1.0f / shadow_map_size);
  set_vector(uniforms.ambient, frame.ambient);
  glBindVertexArray(vertex_array);
  for (const DrawItem& item : list.draws) {
    if (item.kind != DrawKind::surface) continue;
    glUniform1f(uniforms.specular, item.specular);
    draw_indexed(item);
  }
}

}  // namespace myofem::render
