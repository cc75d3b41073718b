// Resolves the multisampled surfaces and composites them over the
// single-sampled background and ground. The multisampled buffer is cleared to
// transparent black and every surface writes alpha 1, so the mean of the
// samples is a premultiplied colour with alpha = coverage; the blend
// (ONE, ONE_MINUS_SRC_ALPHA) then puts it over what is already in the image.
//
// The renderer #defines NUM_SAMPLES (samples per pixel) after the #version line.
#version 330 core

#ifndef NUM_SAMPLES
#define NUM_SAMPLES 4
#endif

uniform sampler2DMS u_samples;  // the multisampled colour buffer

out vec4 o_color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int sample_index = 0; sample_index < NUM_SAMPLES; ++sample_index) {
    sum += texelFetch(u_samples, pixel, sample_index);
  }
  o_color = sum / float(NUM_SAMPLES);
}
