// Blinn-Phong shading of a surface by directional lights, one of which (the
// key light) is shadowed through a depth map with percentage-closer filtering.
// Colours come in as display (sRGB-like, gamma 2.2) values; lighting is done
// in linear space and the result encoded back, so a surface lit head-on by a
// light of radiance 1 shows its own colour.
#version 330 core

const int max_lights = 4;  // Renderer::max_lights

in vec3 v_position;
in vec3 v_normal;
in vec3 v_shadow_coord;

uniform vec3 u_camera_position;                // world, cm
uniform int u_num_lights;                      // 0 .. max_lights
uniform vec3 u_light_to[max_lights];           // unit vectors toward each light
uniform vec3 u_light_radiance[max_lights];     // linear RGB
uniform int u_shadow_light;                    // the light that uses the shadow map, -1 for none
uniform int u_num_shadow_taps;                 // 0 (no shadow) .. 4
uniform sampler2DShadow u_shadow_map;          // depth compare, bilinear
uniform vec2 u_shadow_texel;                   // 1 / shadow map size
uniform vec3 u_ambient;                        // linear RGB irradiance
uniform vec3 u_albedo;                         // linear RGB (the display colour decoded on the CPU)
uniform float u_specular;                      // specular weight
uniform float u_shininess;                     // Blinn-Phong exponent

out vec4 o_color;

vec3 to_display(vec3 linear) { return pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2)); }

// fraction of the key light that reaches this point: the mean of
// u_num_shadow_taps bilinear depth-compare taps (4: a smooth 3 x 3 texel
// filter). A loop with a uniform count really is skipped by llvmpipe, unlike
// an if, whose both sides it runs: with 0 taps no texture is read.
float shadow_visibility() {
  const vec2 offsets[4] = vec2[4](vec2(-0.75, -0.75), vec2(0.75, -0.75), vec2(-0.75, 0.75), vec2(0.75, 0.75));
  float lit = 0.0;
  for (int tap = 0; tap < u_num_shadow_taps; ++tap) {
    lit += texture(u_shadow_map, vec3(v_shadow_coord.xy + offsets[tap] * u_shadow_texel, v_shadow_coord.z));
  }
  return u_num_shadow_taps > 0 ? lit / float(u_num_shadow_taps) : 1.0;
}

void main() {
  vec3 view = normalize(u_camera_position - v_position);
  float normal_length = length(v_normal);
  vec3 normal = normal_length > 0.0 ? v_normal / normal_length : view;

  // llvmpipe runs both sides of a branch (under a mask), so the shadow map is
  // sampled once, outside the light loop, and weights only the key light's term
  vec3 key_light = vec3(0.0);
  vec3 other_lights = vec3(0.0);
  for (int light = 0; light < u_num_lights; ++light) {
    float cosine = max(dot(normal, u_light_to[light]), 0.0);
    vec3 halfway = normalize(u_light_to[light] + view);
    float highlight = cosine > 0.0 ? u_specular * pow(max(dot(normal, halfway), 0.0), u_shininess) : 0.0;
    vec3 term = u_light_radiance[light] * (u_albedo * cosine + vec3(highlight));
    if (light == u_shadow_light) key_light = term; else other_lights += term;
  }
  float visibility = shadow_visibility();
  vec3 color = to_display(u_ambient * u_albedo + other_lights + visibility * key_light);
  o_color = vec4(color, 1.0);
}
