// FEM wireframe segments.
#version 330 core

layout(location = 0) in vec3 a_position;  // world, cm

uniform mat4 u_view_projection;  // world -> camera clip space

void main() { gl_Position = u_view_projection * vec4(a_position, 1.0); }
