// Depth-only pass into the key light's shadow map.
#version 330 core

layout(location = 0) in vec3 a_position;  // world, cm

uniform mat4 u_light_view_projection;  // world -> light clip space (orthographic)
uniform vec4 u_clip_plane;             // geometry where dot((x, 1), plane) < 0 is cut away (below the ground)

void main() {
  gl_Position = u_light_view_projection * vec4(a_position, 1.0);
  gl_ClipDistance[0] = dot(vec4(a_position, 1.0), u_clip_plane);
}
