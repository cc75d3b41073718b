// A triangle that covers the whole viewport, from gl_VertexID alone (no
// vertex attributes): the resolve pass runs resolve.frag once per pixel.
#version 330 core

void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // (0,0), (2,0), (0,2)
  gl_Position = vec4(2.0 * corner - 1.0, 0.0, 1.0);
}
