#include "render/arrow_mesh.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace myofem::render {

namespace {

constexpr float two_pi = 6.28318530717958647692f;
constexpr float min_length = 1e-6f;

// appends one vertex and returns its index
std::uint32_t add_vertex(SurfaceMesh& mesh, const Eigen::Vector3f& position, const Eigen::Vector3f& normal) {
  mesh.positions.push_back(position);
  mesh.normals.push_back(normal);
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

void add_triangle(SurfaceMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.triangles.insert(mesh.triangles.end(), {a, b, c});
}

// a closed disc facing `normal`, centred at `centre`
void add_disc(SurfaceMesh& mesh, const Eigen::Vector3f& centre, const Eigen::Vector3f& normal, float radius,
              const std::vector<Eigen::Vector3f>& radial) {
  const std::uint32_t hub = add_vertex(mesh, centre, normal);
  const std::uint32_t first = hub + 1;
  const auto num_sides = static_cast<std::uint32_t>(radial.size());
  for (const Eigen::Vector3f& direction : radial) add_vertex(mesh, centre + radius * direction, normal);
  for (std::uint32_t side = 0; side < num_sides; ++side) {
    add_triangle(mesh, hub, first + (side + 1) % num_sides, first + side);
  }
}

void add_arrow(SurfaceMesh& mesh, const Arrow& arrow, float radius, const std::vector<float>& cosines,
               const std::vector<float>& sines) {
  const float length = arrow.vector.norm();
  const ArrowShape shape = arrow_shape(radius, length);
  const Eigen::Vector3f axis = arrow.vector / length;
  // a deterministic frame (u, w) around the axis
  const Eigen::Vector3f hint = std::abs(axis.z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX();
  const Eigen::Vector3f u = axis.cross(hint).normalized();
  const Eigen::Vector3f w = axis.cross(u);
  const auto num_sides = static_cast<std::uint32_t>(cosines.size());
  std::vector<Eigen::Vector3f> radial(num_sides);
  for (std::uint32_t side = 0; side < num_sides; ++side) radial[side] = cosines[side] * u + sines[side] * w;

  const Eigen::Vector3f tail = arrow.origin;
  const Eigen::Vector3f neck = arrow.origin + (length - shape.head_length) * axis;
  const Eigen::Vector3f tip = arrow.origin + arrow.vector;

  // shaft side: a ring at the tail and one at the neck
  const auto shaft_first = static_cast<std::uint32_t>(mesh.positions.size());
  for (const Eigen::Vector3f& direction : radial) add_vertex(mesh, tail + shape.shaft_radius * direction, direction);
  for (const Eigen::Vector3f& direction : radial) add_vertex(mesh, neck + shape.shaft_radius * direction, direction);
  for (std::uint32_t side = 0; side < num_sides; ++side) {
    const std::uint32_t next = (side + 1) % num_sides;
    add_triangle(mesh, shaft_first + side, shaft_first + next, shaft_first + num_sides + next);
    add_triangle(mesh, shaft_first + side, shaft_first + num_sides + next, shaft_first + num_sides + side);
  }

  // tail cap and the underside of the head
  add_disc(mesh, tail, -axis, shape.shaft_radius, radial);
  add_disc(mesh, neck, -axis, shape.head_radius, radial);

  // cone: smooth normals tilted toward the tip; one apex vertex per facet
  const float slant = std::hypot(shape.head_length, shape.head_radius);
  const float normal_radial = shape.head_length / slant;
  const float normal_axial = shape.head_radius / slant;
  const auto cone_first = static_cast<std::uint32_t>(mesh.positions.size());
  for (const Eigen::Vector3f& direction : radial) {
    add_vertex(mesh, neck + shape.head_radius * direction, normal_radial * direction + normal_axial * axis);
  }
  for (std::uint32_t side = 0; side < num_sides; ++side) {
    const std::uint32_t next = (side + 1) % num_sides;
    const Eigen::Vector3f mid = (radial[side] + radial[next]).normalized();
    const std::uint32_t apex = add_vertex(mesh, tip, normal_radial * mid + normal_axial * axis);
    add_triangle(mesh, cone_first + side, cone_first + next, apex);
  }
}

}  // namespace

ArrowShape arrow_shape(float radius, float length) {
  const float head_length = std::min(6.0f * radius, 0.5f * length);
  const float head_radius = head_length / 3.0f;
  return {std::min(radius, 0.5f * head_radius), head_radius, head_length};
}

int arrow_num_sides(const std::vector<Arrow>& arrows, float radius, const Camera& camera, int image_height) {
  constexpr int fewest = 8;
  constexpr int most = 24;
  constexpr double edge_pixels = 5.0;
  const Eigen::Vector3d view = camera.target - camera.eye;
  if (!(view.norm() > 0.0) || !(camera.fov_y_deg > 0.0) || image_height <= 0) return fewest;
  const Eigen::Vector3d forward = view.normalized();
  const double focal_pixels = 0.5 * image_height / std::tan(0.5 * camera.fov_y_deg * 3.14159265358979323846 / 180.0);
  double largest_pixels = 0.0;  // the largest head radius in the image
  for (const Arrow& arrow : arrows) {
    const float length = arrow.vector.norm();
    if (!(length >= min_length)) continue;
    const Eigen::Vector3d head = (arrow.origin + arrow.vector).cast<double>();
    const double depth = std::max((head - camera.eye).dot(forward), camera.near_plane);
    largest_pixels = std::max(largest_pixels, arrow_shape(radius, length).head_radius * focal_pixels / depth);
  }
  const double sides = std::ceil(two_pi * largest_pixels / edge_pixels);
  return static_cast<int>(std::clamp(sides, static_cast<double>(fewest), static_cast<double>(most)));
}

SurfaceMesh build_arrow_mesh(const std::vector<Arrow>& arrows, float radius, const Eigen::Vector3f& color,
                             int num_sides) {
  if (!(radius > 0.0f)) throw std::invalid_argument("arrows: radius must be positive");
  if (num_sides < 3) throw std::invalid_argument("arrows: need at least 3 sides");
  SurfaceMesh mesh;
  mesh.color = color;
  mesh.specular = 0.3f;
  const std::size_t vertices_per_arrow = 6 * static_cast<std::size_t>(num_sides) + 2;
  mesh.positions.reserve(arrows.size() * vertices_per_arrow);
  mesh.normals.reserve(arrows.size() * vertices_per_arrow);
  mesh.triangles.reserve(arrows.size() * 15 * static_cast<std::size_t>(num_sides));
  std::vector<float> cosines(num_sides), sines(num_sides);
  for (int side = 0; side < num_sides; ++side) {
    const float angle = two_pi * static_cast<float>(side) / static_cast<float>(num_sides);
    cosines[side] = std::cos(angle);
    sines[side] = std::sin(angle);
  }
  for (const Arrow& arrow : arrows) {
    if (!(arrow.vector.norm() >= min_length)) continue;
    add_arrow(mesh, arrow, radius, cosines, sines);
  }
  return mesh;
}

}  // namespace myofem::render
