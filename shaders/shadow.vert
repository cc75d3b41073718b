// Depth-only pass into the key light's shadow map.
#version 330 core

layout(location = 0) in vec3 a_position;  // world, cm

uniform mat4 u_light_view_projection;  // world -> light clip space (orthographic)

void main() { gl_Position = u_light_view_projection * vec4(a_position, 1.0); }
