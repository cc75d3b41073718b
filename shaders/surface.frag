// Blinn-Phong shading of a surface by directional lights; the first light,
// when NUM_SHADOW_TAPS > 0, is the key light, shadowed through a depth map
// with percentage-closer filtering. Where the surface rides on muscle fibers
// (v_fiber non-zero), part of the highlight is anisotropic (Kajiya-Kay): it
// runs across the fibers as on a bundle of threads, so that the sheen shows
// which way the muscle pulls.
//
// Colours come in as display values, gamma 2 encoded (close to sRGB, and
// decoded and encoded by a square and a square root, which cost llvmpipe far
// less per pixel than pow); lighting is done in linear space (the renderer
// decodes u_albedo) and the result encoded back, so a surface lit head-on by
// a light of radiance 1 shows its own colour.
//
// The renderer #defines NUM_LIGHTS (0 .. 4) and NUM_SHADOW_TAPS (0, 1 or 4) after
// the #version line and compiles a program per combination: llvmpipe runs
// loops with constant bounds unrolled, while a loop over a uniform count, or
// an array indexed by its counter, costs several times more per pixel.
#version 330 core

#ifndef NUM_LIGHTS
#define NUM_LIGHTS 2
#endif
#ifndef NUM_SHADOW_TAPS
#define NUM_SHADOW_TAPS 4
#endif

in vec3 v_position;
in vec3 v_normal;
in vec3 v_shadow_coord;
in vec3 v_albedo;  // linear RGB
in vec3 v_fiber;   // fiber direction, length = the anisotropic highlight's weight

uniform vec3 u_camera_position;  // world, cm
#if NUM_LIGHTS > 0
uniform vec3 u_light_to[NUM_LIGHTS];        // unit vectors toward each light
uniform vec3 u_light_radiance[NUM_LIGHTS];  // linear RGB
#endif
uniform sampler2DShadow u_shadow_map;  // depth compare, bilinear
uniform vec2 u_shadow_texel;           // 1 / shadow map size
uniform vec3 u_ambient;                // linear RGB irradiance
uniform float u_specular;              // specular weight

out vec4 o_color;

vec3 to_display(vec3 linear) { return sqrt(clamp(linear, 0.0, 1.0)); }

// x^32, the Blinn-Phong highlight, by five squarings (pow is exp2(log2) per lane)
float highlight_power(float x) {
  float power = x * x;
  power *= power;
  power *= power;
  power *= power;
  return power * power;
}

// sin^64 of the angle between the fiber and the halfway vector, from its
// cosine: (1 - c^2)^32 by five squarings
float fiber_highlight_power(float cosine) {
  float power = max(1.0 - cosine * cosine, 0.0);
  power *= power;
  power *= power;
  power *= power;
  power *= power;
  return power * power;
}

// fraction of the key light that reaches this point: the mean of four
// bilinear depth-compare taps, i.e. a smooth 3 x 3 texel filter, or one
// bilinear tap where the map's texels are smaller than a couple of pixels
float shadow_visibility() {
#if NUM_SHADOW_TAPS == 1
  return texture(u_shadow_map, v_shadow_coord);
#elif NUM_SHADOW_TAPS > 0
  vec2 step = 0.75 * u_shadow_texel;
  float lit = texture(u_shadow_map, vec3(v_shadow_coord.xy + vec2(-step.x, -step.y), v_shadow_coord.z));
  lit += texture(u_shadow_map, vec3(v_shadow_coord.xy + vec2(step.x, -step.y), v_shadow_coord.z));
  lit += texture(u_shadow_map, vec3(v_shadow_coord.xy + vec2(-step.x, step.y), v_shadow_coord.z));
  lit += texture(u_shadow_map, vec3(v_shadow_coord.xy + vec2(step.x, step.y), v_shadow_coord.z));
  return 0.25 * lit;
#else
  return 1.0;
#endif
}

void main() {
  vec3 view = normalize(u_camera_position - v_position);
  float normal_length = length(v_normal);
  vec3 normal = normal_length > 0.0 ? v_normal / normal_length : view;

  // the fiber direction in the surface's tangent plane, and the weight of its highlight
  float fiber_weight = length(v_fiber);
  vec3 fiber = v_fiber - dot(v_fiber, normal) * normal;
  float fiber_length = length(fiber);
  fiber = fiber_length > 1e-6 ? fiber / fiber_length : vec3(0.0);
  fiber_weight = fiber_length > 1e-6 ? min(fiber_weight, 1.0) : 0.0;

  vec3 radiance = u_ambient * v_albedo;
#if NUM_LIGHTS > 0
  for (int light = 0; light < NUM_LIGHTS; ++light) {
    float cosine = max(dot(normal, u_light_to[light]), 0.0);
    vec3 halfway = normalize(u_light_to[light] + view);
    float isotropic = highlight_power(max(dot(normal, halfway), 0.0));
    float along_fibers = 0.6 * fiber_highlight_power(dot(fiber, halfway)) * sqrt(cosine);
    float highlight = cosine > 0.0 ? u_specular * mix(isotropic, along_fibers, fiber_weight) : 0.0;
    vec3 term = u_light_radiance[light] * (v_albedo * cosine + vec3(highlight));
    // light 0 is the key light when there is a shadow map
    if (NUM_SHADOW_TAPS > 0 && light == 0) term *= shadow_visibility();
    radiance += term;
  }
#endif
  o_color = vec4(to_display(radiance), 1.0);
}
