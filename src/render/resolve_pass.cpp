#include "render/resolve_pass.hpp"

#include "render/gl_utils.hpp"

namespace myofem::render {

ResolvePass::ResolvePass(const std::string& shader_dir, int samples)
    : m_program(load_shader_source(shader_dir + "/tiles.vert"), load_shader_source(shader_dir + "/resolve.frag"),
                "#define NUM_SAMPLES " + std::to_string(samples) + "\n"),
      m_samples(m_program.uniform_location("u_samples")) {}

void ResolvePass::create_vertex_array() {
  m_vertex_array = make_gl_vertex_array();
  m_vertices = make_gl_buffer();
  glBindVertexArray(m_vertex_array.get());
  glBindBuffer(GL_ARRAY_BUFFER, m_vertices.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
}

void ResolvePass::draw(const std::vector<PixelRect>& runs, int width, int height, GLuint output_framebuffer,
                       GLuint multisample_color) {
  // the runs as two triangles each, in normalised device coordinates (exact pixel edges)
  m_corners.clear();
  for (const PixelRect& r : runs) {
    const float x0 = 2.0f * static_cast<float>(r.x) / static_cast<float>(width) - 1.0f;
    const float x1 = 2.0f * static_cast<float>(r.x + r.width) / static_cast<float>(width) - 1.0f;
    const float y0 = 2.0f * static_cast<float>(r.y) / static_cast<float>(height) - 1.0f;
    const float y1 = 2.0f * static_cast<float>(r.y + r.height) / static_cast<float>(height) - 1.0f;
    m_corners.insert(m_corners.end(), {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1});
  }
  glBindVertexArray(m_vertex_array.get());
  upload(GL_ARRAY_BUFFER, m_vertices, m_vertices_capacity, m_corners);
  // the mean of the samples, premultiplied, over the output: dst = src + (1 - src_alpha) dst
  glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  m_program.use();
  glActiveTexture(GL_TEXTURE0 + samples_unit);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, multisample_color);
  glUniform1i(m_samples, samples_unit);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m_corners.size() / 2));
  glDisable(GL_BLEND);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glActiveTexture(GL_TEXTURE0 + shadow_map_unit);
}

}  // namespace myofem::render
