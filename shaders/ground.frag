// The ground plane: flat, matte, lit by the same lights as the surfaces. Its
// normal is constant, so the renderer computes its lit and fully shadowed
// colours once per frame; per pixel there is only the key light's shadow
// (the same filter as surface.frag) and the fade into the background far
// away, which hides the plane's edge and horizon.
//
// The renderer draws the part of the plane that can be in shadow with
// u_num_shadow_taps = 4 and the rest with 0, which llvmpipe then skips.
#version 330 core

in vec3 v_position;
in vec3 v_normal;
in vec3 v_shadow_coord;

uniform int u_num_shadow_taps;         // 0 (never in shadow) .. 4
uniform sampler2DShadow u_shadow_map;  // depth compare, bilinear
uniform vec2 u_shadow_texel;           // 1 / shadow map size
uniform vec3 u_lit_color;              // display RGB in full key light
uniform vec3 u_shadowed_color;         // display RGB in the key light's shadow
uniform vec4 u_fade;                   // xy centre (cm), radii z .. w over which the colour fades
uniform vec3 u_background;             // display RGB the ground fades to

out vec4 o_color;

float shadow_visibility() {
  const vec2 offsets[4] = vec2[4](vec2(-0.75, -0.75), vec2(0.75, -0.75), vec2(-0.75, 0.75), vec2(0.75, 0.75));
  float lit = 0.0;
  for (int tap = 0; tap < u_num_shadow_taps; ++tap) {
    lit += texture(u_shadow_map, vec3(v_shadow_coord.xy + offsets[tap] * u_shadow_texel, v_shadow_coord.z));
  }
  return u_num_shadow_taps > 0 ? lit / float(u_num_shadow_taps) : 1.0;
}

void main() {
  vec3 color = mix(u_shadowed_color, u_lit_color, shadow_visibility());
  float fade = smoothstep(u_fade.z, u_fade.w, distance(v_position.xy, u_fade.xy));
  o_color = vec4(mix(color, u_background, fade), 1.0);
}
