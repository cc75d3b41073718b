// The ground plane: flat, matte, lit by the same lights as the surfaces. Its
// normal is constant, so the renderer computes its lit and fully shadowed
// colours once per frame; per pixel there is only the key light's shadow
// (the same filter as surface.frag), the contact shadow (an occlusion map
// of what is near the ground, contact_blur.frag) and the fade into the
// background far away, which hides the plane's edge and horizon.
//
// The renderer #defines NUM_SHADOW_TAPS after the #version line: 4 (or 1,
// where the shadow map's texels are smaller than a couple of pixels) for the
// part of the plane that the key light's shadow can reach, 0 for the rest;
// CONTACT_SHADOW 1 where the contact shadow can fall (the same part), else 0.
#version 330 core

#ifndef NUM_SHADOW_TAPS
#define NUM_SHADOW_TAPS 4
#endif
#ifndef CONTACT_SHADOW
#define CONTACT_SHADOW 1
#endif

in vec3 v_position;
in vec3 v_normal;
in vec3 v_shadow_coord;

uniform sampler2DShadow u_shadow_map;  // depth compare, bilinear
uniform vec2 u_shadow_texel;           // 1 / shadow map size
uniform vec3 u_lit_color;              // display RGB in full key light
uniform vec3 u_shadowed_color;         // display RGB in the key light's shadow
uniform vec4 u_fade;                   // xy centre (cm), radii z .. w over which the colour fades
uniform vec3 u_background;             // display RGB the ground fades to
uniform sampler2D u_contact;           // contact occlusion in [0, 1] (r)
uniform vec4 u_contact_transform;      // world xy -> u_contact's coordinates: xy * scale (xy) + offset (zw)
uniform float u_contact_strength;      // darkening at occlusion 1 (0: none)

out vec4 o_color;

void main() {
#if NUM_SHADOW_TAPS == 1
  vec3 color = mix(u_shadowed_color, u_lit_color, texture(u_shadow_map, v_shadow_coord));
#elif NUM_SHADOW_TAPS > 0
  vec2 step = 0.75 * u_shadow_texel;
  float lit = texture(u_shadow_map, vec3(v_shadow_coord.xy + vec2(-step.x, -step.y), v_shadow_coord.z));
  lit += texture(u_shadow_map, vec3(v_shadow_coord.xy + vec2(step.x, -step.y), v_shadow_coord.z));
  lit += texture(u_shadow_map, vec3(v_shadow_coord.xy + vec2(-step.x, step.y), v_shadow_coord.z));
  lit += texture(u_shadow_map, vec3(v_shadow_coord.xy + vec2(step.x, step.y), v_shadow_coord.z));
  vec3 color = mix(u_shadowed_color, u_lit_color, 0.25 * lit);
#else
  vec3 color = u_lit_color;
#endif
#if CONTACT_SHADOW
  float occlusion = texture(u_contact, v_position.xy * u_contact_transform.xy + u_contact_transform.zw).r;
  color *= 1.0 - u_contact_strength * occlusion;
#endif
  float fade = smoothstep(u_fade.z, u_fade.w, distance(v_position.xy, u_fade.xy));
  o_color = vec4(mix(color, u_background, fade), 1.0);
}
