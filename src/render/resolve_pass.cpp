#include "render/resolve_pass.hpp"

#include "render/gl_utils.hpp"

namespace myofem::render {

ResolvePass::ResolvePass(const std::string& shader_dir, int samples)
    : m_program(load_shader_source(shader_dir + "/resolve.vert"), load_shader_source(shader_dir + "/resolve.frag"),
                "#define NUM_SAMPLES " + std::to_string(samples) + "\n"),
      m_samples(m_program.uniform_location("u_samples")) {}

void ResolvePass::draw(const PixelRect& rect, GLuint output_framebuffer, GLuint multisample_color,
                       GLuint empty_vertex_array) const {
  // the mean of the samples, premultiplied, over the output: dst = src + (1 - src_alpha) dst
  glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x, rect.y, rect.width, rect.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  m_program.use();
  glActiveTexture(GL_TEXTURE0 + samples_unit);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, multisample_color);
  glUniform1i(m_samples, samples_unit);
  glBindVertexArray(empty_vertex_array);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glActiveTexture(GL_TEXTURE0 + shadow_map_unit);
}

}  // namespace myofem::render
