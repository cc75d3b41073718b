// Surfaces (muscle, props, arrows, ground): world-space position and normal
// for Blinn-Phong shading, the albedo (decoded from the display colour), the
// fiber direction for the anisotropic highlight, and the position in the key
// light's shadow map.
#version 330 core

layout(location = 0) in vec3 a_position;  // world, cm
layout(location = 1) in vec3 a_normal;    // world, any length
layout(location = 2) in vec3 a_color;     // display RGB in [0, 1]
layout(location = 3) in vec3 a_fiber;     // fiber direction, length = the highlight's weight (0: none)

uniform mat4 u_view_projection;        // world -> camera clip space
uniform mat4 u_shadow_matrix;          // world -> shadow map texture coordinates in [0, 1]^3
uniform float u_shadow_normal_offset;  // cm: the shadow lookup point moves this far along the normal
uniform vec4 u_clip_plane;             // geometry where dot((x, 1), plane) < 0 is cut away (below the ground)

out vec3 v_position;
out vec3 v_normal;
out vec3 v_shadow_coord;
out vec3 v_albedo;  // linear RGB
out vec3 v_fiber;

void main() {
  float normal_length = length(a_normal);
  vec3 unit_normal = normal_length > 0.0 ? a_normal / normal_length : vec3(0.0);
  v_position = a_position;
  v_normal = unit_normal;
  vec3 display = clamp(a_color, 0.0, 1.0);
  v_albedo = display * display;  // gamma 2, as surface.frag's to_display inverts
  v_fiber = a_fiber;
  // an orthographic light: w stays 1, no division needed
  v_shadow_coord = (u_shadow_matrix * vec4(a_position + u_shadow_normal_offset * unit_normal, 1.0)).xyz;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  gl_ClipDistance[0] = dot(vec4(a_position, 1.0), u_clip_plane);
}
