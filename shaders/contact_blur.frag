// The contact shadow's occlusion map, in two passes over a small texture
// (the renderer #defines PASS after the #version line):
//   PASS 0: from the height map (the depth of the casters seen from the
//           ground, looking up: 0 at the ground, 1 at the contact reach or
//           nothing), occlusion = (1 - height)^2, blurred along x;
//   PASS 1: the same blur along y.
// Nine taps of a binomial kernel, u_step apart (texture coordinates), so the
// shadow widens with the reach rather than with the map's resolution.
#version 330 core

#ifndef PASS
#define PASS 0
#endif

uniform sampler2D u_source;  // PASS 0: the height map (depth); PASS 1: the first pass' occlusion
uniform vec2 u_step;         // between taps, texture coordinates
uniform vec2 u_texel;        // 1 / map size

out vec4 o_color;

float occlusion_at(vec2 coord) {
#if PASS == 0
  float height = texture(u_source, coord).r;
  float open = clamp(height, 0.0, 1.0);
  return (1.0 - open) * (1.0 - open);
#else
  return texture(u_source, coord).r;
#endif
}

void main() {
  vec2 coord = gl_FragCoord.xy * u_texel;
  float sum = 70.0 * occlusion_at(coord);
  sum += 56.0 * (occlusion_at(coord - u_step) + occlusion_at(coord + u_step));
  sum += 28.0 * (occlusion_at(coord - 2.0 * u_step) + occlusion_at(coord + 2.0 * u_step));
  sum += 8.0 * (occlusion_at(coord - 3.0 * u_step) + occlusion_at(coord + 3.0 * u_step));
  sum += occlusion_at(coord - 4.0 * u_step) + occlusion_at(coord + 4.0 * u_step);
  o_color = vec4(vec3(sum / 256.0), 1.0);
}
