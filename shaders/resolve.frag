// Resolves the multisampled surfaces and composites them over the
// single-sampled background and ground. The multisampled buffer is cleared to
// transparent black and every surface writes alpha 1, so the mean of the
// samples is a premultiplied colour with alpha = coverage; the blend
// (ONE, ONE_MINUS_SRC_ALPHA) then puts it over what is already in the image.
#version 330 core

uniform sampler2DMS u_samples;  // the multisampled colour buffer
uniform int u_num_samples;      // samples per pixel

out vec4 o_color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int sample_index = 0; sample_index < u_num_samples; ++sample_index) {
    sum += texelFetch(u_samples, pixel, sample_index);
  }
  o_color = sum / float(u_num_samples);
}
