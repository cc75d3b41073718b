#include "render/shadow_pass.hpp"

#include <algorithm>

#include "render/gl_utils.hpp"
#include "render/renderer.hpp"
#include "render/transforms.hpp"

namespace myofem::render {

namespace {

// shadow acne guards: slope-scaled depth offset in the shadow pass, and the
// receiver's lookup point moved this many shadow texels along its normal
constexpr float shadow_offset_factor = 2.0f;
constexpr float shadow_offset_units = 4.0f;
constexpr float shadow_normal_offset_texels = 1.5f;
constexpr int shadow_map_size = Renderer::shadow_map_size;

}  // namespace

int shadow_taps(double texel_size, double distance, double focal_pixels) {
  const double pixels = texel_size * focal_pixels / std::max(distance, 1e-9);
  return pixels < single_tap_below_pixels ? 1 : num_shadow_taps;
}

ShadowPass::ShadowPass(const std::string& shader_dir)
    : m_program(shader_dir + "/shadow.vert", shader_dir + "/shadow.frag"),
      m_light_view_projection(m_program.uniform_location("u_light_view_projection")),
      m_clip_plane(m_program.uniform_location("u_clip_plane")) {}

void ShadowPass::create_map() {
  m_depth = make_gl_texture();
  glActiveTexture(GL_TEXTURE0 + shadow_map_unit);
  glBindTexture(GL_TEXTURE_2D, m_depth.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, shadow_map_size, shadow_map_size, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  // hardware depth compare with bilinear filtering: each lookup is a 2 x 2 PCF
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  // outside the map nothing casts a shadow: the border is at the far plane
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const GLfloat far_border[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, far_border);

  m_framebuffer = make_gl_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, m_depth.get(), 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  check_framebuffer("shadow map");
}

ShadowSetup ShadowPass::draw(const SceneBounds& bounds, const FrameLights& lights, GLuint vertex_array,
                             std::size_t num_caster_indices, const Eigen::Vector4f& clip_plane) {
  ShadowSetup shadow;
  if (lights.key_light < 0) return shadow;
  const Eigen::Matrix4d light_matrix = shadow_view_projection(lights.key_direction, bounds.centre, bounds.radius);
  // clip space [-1, 1] -> texture space [0, 1]
  Eigen::Matrix4d to_texture = Eigen::Matrix4d::Identity();
  to_texture.topLeftCorner<3, 3>() *= 0.5;
  to_texture.topRightCorner<3, 1>().setConstant(0.5);
  shadow.matrix = to_texture * light_matrix;
  shadow.normal_offset = static_cast<float>(shadow_normal_offset_texels * 2.0 * bounds.radius / shadow_map_size);
  shadow.num_taps = num_shadow_taps;

  glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.get());
  glViewport(0, 0, shadow_map_size, shadow_map_size);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(shadow_offset_factor, shadow_offset_units);
  m_program.use();
  set_matrix(m_light_view_projection, light_matrix);
  set_plane(m_clip_plane, clip_plane);
  glBindVertexArray(vertex_array);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(num_caster_indices), GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  return shadow;
}

void ShadowPass::bind_map() const { glBindTexture(GL_TEXTURE_2D, m_depth.get()); }

}  // namespace myofem::render
