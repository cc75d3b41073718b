// Rectangles of the image given as triangles in normalised device
// coordinates: the resolve pass runs resolve.frag only on the tiles that
// geometry covers.
#version 330 core

layout(location = 0) in vec2 a_position;  // normalised device coordinates

void main() { gl_Position = vec4(a_position, 0.0, 1.0); }
