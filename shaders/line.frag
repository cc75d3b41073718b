// FEM wireframe segments: one flat display colour, unlit.
#version 330 core

uniform vec3 u_color;  // display RGB

out vec4 o_color;

void main() { o_color = vec4(u_color, 1.0); }
