#include "render/ground_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "render/gl_utils.hpp"
#include "render/ground_plane.hpp"
#include "render/renderer.hpp"

namespace myofem::render {

namespace {

// the ground fades to the background between these multiples of the scene radius
constexpr float ground_fade_start = 4.0f;
constexpr float ground_fade_end = 12.0f;
// the part of the ground that may be in shadow is widened by this many shadow
// texels (the filter's reach, the normal offset and rounding)
constexpr double shadow_reach_texels = 6.0;

// appends the rectangle as two triangles of normal +z
void append_ground_rect(const GroundRect& rect, float height, DrawList& list) {
  if (rect.is_empty()) return;
  const auto base = static_cast<std::uint32_t>(list.vertex_data.size() / floats_per_vertex);
  const double corners[4][2] = {{rect.x0, rect.y0}, {rect.x1, rect.y0}, {rect.x1, rect.y1}, {rect.x0, rect.y1}};
  for (const auto& corner : corners)
    list.append_plain_vertex({static_cast<float>(corner[0]), static_cast<float>(corner[1]), height}, Eigen::Vector3f::UnitZ());
  list.index_data.insert(list.index_data.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

}  // namespace

GroundPass::Variant::Variant(const ShaderSource& vertex, const ShaderSource& fragment, int num_taps, bool contact)
    : program(vertex, fragment,
              "#define NUM_SHADOW_TAPS " + std::to_string(num_taps) + "\n#define CONTACT_SHADOW " + (contact ? "1" : "0") +
                  "\n") {
  uniforms.view_projection = program.uniform_location("u_view_projection");
  uniforms.shadow_matrix = program.uniform_location("u_shadow_matrix");
  uniforms.shadow_normal_offset = program.uniform_location("u_shadow_normal_offset");
  uniforms.shadow_map = program.uniform_location("u_shadow_map");
  uniforms.shadow_texel = program.uniform_location("u_shadow_texel");
  uniforms.lit_color = program.uniform_location("u_lit_color");
  uniforms.shadowed_color = program.uniform_location("u_shadowed_color");
  uniforms.fade = program.uniform_location("u_fade");
  uniforms.background = program.uniform_location("u_background");
  uniforms.contact = program.uniform_location("u_contact");
  uniforms.contact_transform = program.uniform_location("u_contact_transform");
  uniforms.contact_strength = program.uniform_location("u_contact_strength");
  uniforms.clip_plane = program.uniform_location("u_clip_plane");
}

GroundPass::GroundPass(const ShaderSource& surface_vertex, const ShaderSource& ground_fragment)
    : m_open(surface_vertex, ground_fragment, 0, false),
      m_reach_untapped(surface_vertex, ground_fragment, 0, true),
      m_reach_single(surface_vertex, ground_fragment, 1, true),
      m_reach(surface_vertex, ground_fragment, num_shadow_taps, true) {}

void GroundPass::append(const Frame& frame, const SceneBounds& bounds, const FrameLights& lights, DrawList& list) {
  // the plane within the far plane of the eye and within the fade radius of
  // the scene (beyond it the ground has the background's colour): the part the
  // key light's shadow may reach, and the rest in up to four strips around it
  const double far_reach = frame.camera.far_plane;
  const double fade_reach = ground_fade_end * bounds.radius;
  const Eigen::Vector3d& eye = frame.camera.eye;
  const Eigen::Vector3d& centre = bounds.centre;
  const GroundRect whole =
      intersection({eye.x() - far_reach, eye.y() - far_reach, eye.x() + far_reach, eye.y() + far_reach},
                   {centre.x() - fade_reach, centre.y() - fade_reach, centre.x() + fade_reach, centre.y() + fade_reach});
  if (whole.is_empty()) return;
  GroundRect reach;
  if (lights.key_light >= 0) {
    // the filter reaches about two texels; the light's texels stretch by 1 / cos(incidence) on the ground
    const Eigen::Vector3d& direction = lights.key_direction;
    const double texel = 2.0 * bounds.radius / Renderer::shadow_map_size;
    const double margin = shadow_reach_texels * texel / std::max(std::abs(direction.normalized().z()), 1e-6);
    const Eigen::Map<const Eigen::Matrix3Xf, 0, Eigen::OuterStride<>> casters(
        list.vertex_data.data(), 3, static_cast<Eigen::Index>(list.num_caster_vertices),
        Eigen::OuterStride<>(floats_per_vertex));
    reach = intersection(shadow_reach(direction, casters, frame.ground_height, margin), whole);
  }
  if (frame.contact_shadow)
    reach = bounding(reach, intersection(contact_footprint(list, frame.ground_height, bounds.radius), whole));
  const float height = frame.ground_height;

  DrawItem shadowed;
  shadowed.kind = DrawKind::shadowed_ground;
  shadowed.first_index = list.index_data.size();
  append_ground_rect(reach, height, list);
  shadowed.num_indices = list.index_data.size() - shadowed.first_index;
  if (shadowed.num_indices > 0) list.draws.push_back(shadowed);

  DrawItem open;
  open.kind = DrawKind::open_ground;
  open.first_index = list.index_data.size();
  for (const GroundRect& strip : ground_around(whole, reach))
    append_ground_rect(strip, height, list);
  open.num_indices = list.index_data.size() - open.first_index;
  if (open.num_indices > 0) list.draws.push_back(open);
}

void GroundPass::draw(const Frame& frame, const Eigen::Matrix4d& camera_matrix, const SceneBounds& bounds,
                      const FrameLights& lights, const ShadowSetup& shadow, const ContactShadowSetup& contact,
                      const DrawList& list, GLuint vertex_array) const {
  constexpr int shadow_map_size = Renderer::shadow_map_size;
  // the ground's normal is +z: its lit and shadowed colours are the same everywhere
  const Eigen::Vector3f albedo = display_to_linear(frame.ground_color);
  Eigen::Vector3f shadowed = frame.ambient.cwiseProduct(albedo);
  Eigen::Vector3f lit = shadowed;
  for (int light = 0; light < lights.num_lights; ++light) {
    const float cosine = std::max(lights.toward[3 * light + 2], 0.0f);
    const Eigen::Map<const Eigen::Vector3f> radiance(&lights.radiance[3 * light]);
    const Eigen::Vector3f term = cosine * radiance.cwiseProduct(albedo);
    lit += term;
    if (light != lights.key_light) shadowed += term;
  }
  const auto radius = static_cast<float>(bounds.radius);
  glBindVertexArray(vertex_array);
  for (const DrawItem& item : list.draws) {
    if (item.kind == DrawKind::surface) continue;
    const Variant& variant = item.kind == DrawKind::open_ground ? m_open
                             : shadow.num_taps == 0            ? m_reach_untapped
                             : shadow.num_taps == 1            ? m_reach_single
                                                               : m_reach;
    const Uniforms& uniforms = variant.uniforms;
    variant.program.use();
    set_matrix(uniforms.view_projection, camera_matrix);
    set_plane(uniforms.clip_plane, Eigen::Vector4f(0.0f, 0.0f, 0.0f, 1.0f));  // the ground itself is kept
    set_matrix(uniforms.shadow_matrix, shadow.matrix);
    glUniform1f(uniforms.shadow_normal_offset, shadow.normal_offset);
    glUniform1i(uniforms.shadow_map, shadow_map_unit);
    glUniform2f(uniforms.shadow_texel, 1.0f / shadow_map_size, 1.0f / shadow_map_size);
    set_vector(uniforms.lit_color, linear_to_display(lit));
    set_vector(uniforms.shadowed_color, linear_to_display(shadowed));
    glUniform4f(uniforms.fade, static_cast<float>(bounds.centre.x()), static_cast<float>(bounds.centre.y()),
                ground_fade_start * radius, ground_fade_end * radius);
    set_vector(uniforms.background, frame.background);
    glUniform1i(uniforms.contact, contact_unit);
    const Eigen::Vector4f& transform = contact.transform;
    glUniform4f(uniforms.contact_transform, transform.x(), transform.y(), transform.z(), transform.w());
    glUniform1f(uniforms.contact_strength, contact.strength);
    draw_indexed(item);
  }
}

}  // namespace myofem::render
