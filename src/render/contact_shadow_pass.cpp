#include "render/contact_shadow_pass.hpp"

#include <algorithm>
#include <limits>

#include "render/gl_utils.hpp"

namespace myofem::render {

namespace {

// how dark the ground gets under a caster that touches it
constexpr float contact_strength = 0.55f;
// the blur's half-width, in units of the reach: the shadow spreads about as
// far sideways as a caster may be above the ground
constexpr double blur_per_reach = 1.0;
constexpr int blur_steps = 4;  // taps each side of contact_blur.frag's kernel

GlTexture make_map(GLenum internal_format, GLenum format, GLenum type, GLint wrap) {
  GlTexture texture = make_gl_texture();
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), ContactShadowPass::map_size,
               ContactShadowPass::map_size, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  const GLfloat none[] = {0.0f, 0.0f, 0.0f, 0.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, none);
  return texture;
}

GlFramebuffer make_target(GLenum attachment, const GlTexture& texture, const char* which) {
  GlFramebuffer framebuffer = make_gl_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture.get(), 0);
  if (attachment == GL_DEPTH_ATTACHMENT) {
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
  }
  check_framebuffer(which);
  return framebuffer;
}

}  // namespace

GroundRect contact_footprint(const DrawList& list, float ground_height, double scene_radius) {
  const double reach = contact_reach_per_radius * scene_radius;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (std::size_t vertex = 0; vertex < list.num_caster_vertices; ++vertex) {
    const float* position = list.vertex_data.data() + floats_per_vertex * vertex;
    if (!(position[2] <= ground_height + reach)) continue;
    x0 = std::min(x0, static_cast<double>(position[0]));
    x1 = std::max(x1, static_cast<double>(position[0]));
    y0 = std::min(y0, static_cast<double>(position[1]));
    y1 = std::max(y1, static_cast<double>(position[1]));
  }
  if (!(x1 >= x0 && y1 >= y0)) return {};
  const double blur = 1.5 * blur_per_reach * reach;
  return {x0 - blur, y0 - blur, x1 + blur, y1 + blur};
}

ContactShadowPass::ContactShadowPass(const std::string& shader_dir)
    : m_height_program(shader_dir + "/shadow.vert", shader_dir + "/shadow.frag"),
      m_height_matrix(m_height_program.uniform_location("u_light_view_projection")),
      m_blur_x(load_shader_source(shader_dir + "/resolve.vert"), load_shader_source(shader_dir + "/contact_blur.frag"),
               "#define PASS 0\n"),
      m_blur_y(load_shader_source(shader_dir + "/resolve.vert"), load_shader_source(shader_dir + "/contact_blur.frag"),
               "#define PASS 1\n") {}

void ContactShadowPass::create_maps() {
  glActiveTexture(GL_TEXTURE0 + contact_unit);
  m_height = make_map(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, GL_CLAMP_TO_EDGE);
  m_height_framebuffer = make_target(GL_DEPTH_ATTACHMENT, m_height, "contact height map");
  m_blurred_x = make_map(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_CLAMP_TO_EDGE);
  m_blurred_x_framebuffer = make_target(GL_COLOR_ATTACHMENT0, m_blurred_x, "contact blur");
  // outside the footprint nothing is near the ground: the border is no occlusion
  m_occlusion = make_map(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_CLAMP_TO_BORDER);
  m_occlusion_framebuffer = make_target(GL_COLOR_ATTACHMENT0, m_occlusion, "contact occlusion");
  glActiveTexture(GL_TEXTURE0 + shadow_map_unit);
}

ContactShadowSetup ContactShadowPass::draw(const DrawList& list, float ground_height, double scene_radius,
                                           GLuint vertex_array, GLuint empty_vertex_array) {
  ContactShadowSetup setup;
  const double reach = contact_reach_per_radius * scene_radius;
  const double blur = blur_per_reach * reach;
  const GroundRect footprint = contact_footprint(list, ground_height, scene_radius);
  if (footprint.is_empty()) return setup;
  const double x0 = footprint.x0, y0 = footprint.y0;
  const double width = footprint.x1 - footprint.x0, depth = footprint.y1 - footprint.y0;

  // seen from the ground looking up: depth 0 at the ground, 1 at the reach
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Zero();
  matrix(0, 0) = 2.0 / width;
  matrix(0, 3) = -2.0 * x0 / width - 1.0;
  matrix(1, 1) = 2.0 / depth;
  matrix(1, 3) = -2.0 * y0 / depth - 1.0;
  matrix(2, 2) = 2.0 / reach;
  matrix(2, 3) = -2.0 * ground_height / reach - 1.0;
  matrix(3, 3) = 1.0;
  glBindFramebuffer(GL_FRAMEBUFFER, m_height_framebuffer.get());
  glViewport(0, 0, map_size, map_size);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  m_height_program.use();
  set_matrix(m_height_matrix, matrix);
  glBindVertexArray(vertex_array);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(list.num_caster_indices), GL_UNSIGNED_INT, nullptr);

  // occlusion, blurred along x then y
  glDisable(GL_DEPTH_TEST);
  glActiveTexture(GL_TEXTURE0 + contact_unit);
  glBindVertexArray(empty_vertex_array);
  const float texel = 1.0f / map_size;
  const auto step_x = static_cast<float>(blur / blur_steps / width);
  const auto step_y = static_cast<float>(blur / blur_steps / depth);
  const struct {
    const ShaderProgram& program;
    const GlFramebuffer& target;
    const GlTexture& source;
    float step_x, step_y;
  } passes[] = {{m_blur_x, m_blurred_x_framebuffer, m_height, step_x, 0.0f},
                {m_blur_y, m_occlusion_framebuffer, m_blurred_x, 0.0f, step_y}};
  for (const auto& pass : passes) {
    glBindFramebuffer(GL_FRAMEBUFFER, pass.target.get());
    pass.program.use();
    glBindTexture(GL_TEXTURE_2D, pass.source.get());
    glUniform1i(pass.program.uniform_location("u_source"), contact_unit);
    glUniform2f(pass.program.uniform_location("u_step"), pass.step_x, pass.step_y);
    glUniform2f(pass.program.uniform_location("u_texel"), texel, texel);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glBindTexture(GL_TEXTURE_2D, m_occlusion.get());
  glActiveTexture(GL_TEXTURE0 + shadow_map_unit);

  setup.transform = Eigen::Vector4f(static_cast<float>(1.0 / width), static_cast<float>(1.0 / depth),
                                    static_cast<float>(-x0 / width), static_cast<float>(-y0 / depth));
  setup.strength = contact_strength;
  return setup;
}

void ContactShadowPass::bind_map() const { glBindTexture(GL_TEXTURE_2D, m_occlusion.get()); }

}  // namespace myofem::render
