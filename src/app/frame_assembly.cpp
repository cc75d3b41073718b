#include "app/frame_assembly.hpp"

#include <Eigen/Geometry>

#include <algorithm>

#include "embed/vertex_normals.hpp"
#include "fem/boundary_faces.hpp"
#include "fem/hex20.hpp"
#include "model/dynamics.hpp"
#include "muscle/fiber_bundle.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::app {

namespace {

Eigen::Vector3f to_float(const Eigen::Vector3d& v) { return v.cast<float>(); }

constexpr double mesh_surface_specular = 0.3;
// default arrows: the frog's 0.5 cm (by 0.03 cm) on its 3.1 cm bounding radius
constexpr double arrow_length_per_radius = 0.15;
constexpr double arrow_radius_per_length = 0.06;

/// A rotation taking `up` to +z (the renderer's up; its ground is z = const).
Eigen::Matrix3d rotation_to_z_up(const Eigen::Vector3d& up) {
  return Eigen::Quaterniond::FromTwoVectors(up.normalized(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

/// The natural direction of each element's fibers (-1 where it has none).
std::vector<int> fiber_directions_of_elements(const scene::Scene& scene) {
  std::vector<int> directions(scene.mesh.num_elements(), -1);
  if (!scene.muscle) return directions;
  const scene::MuscleSpec& m = *scene.muscle;
  const std::vector<int> chosen = m.fiber_axis ? muscle::natural_directions_along(scene.mesh, m.elements, *m.fiber_axis)
                                               : std::vector<int>(m.elements.size(), static_cast<int>(m.fiber_direction));
  for (std::size_t i = 0; i < m.elements.size(); ++i) directions[m.elements[i]] = chosen[i];
  return directions;
}

/// Each node's element (a muscle element where one holds it) and natural coordinates there.
void node_hosts(const fem::Mesh& mesh, const std::vector<int>& directions, const std::vector<int>& nodes,
                std::vector<int>& elements, embed::SurfaceEmbedding::Positions& natural) {
  std::vector<int> host(mesh.num_nodes(), -1), corner(mesh.num_nodes(), 0);
  for (int e = 0; e < mesh.num_elements(); ++e)
    for (int a = 0; a < fem::hex20::num_nodes; ++a) {
      const int node = mesh.elements(e, a);
      if (host[node] < 0 || (directions[host[node]] < 0 && directions[e] >= 0)) {
        host[node] = e;
        corner[node] = a;
      }
    }
  elements.resize(nodes.size());
  natural.resize(static_cast<Eigen::Index>(nodes.size()), 3);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    elements[i] = host[nodes[i]];
    const auto& xi = fem::hex20::natural_coords[corner[nodes[i]]];
    natural.row(static_cast<Eigen::Index>(i)) << xi[0], xi[1], xi[2];
  }
}

}  // namespace

FrameAssembly::FrameAssembly(const scene::Scene& scene)
    : m_scene(scene),
      m_reference(Eigen::Map<const Eigen::VectorXd>(scene.mesh.nodes.data(), scene.mesh.nodes.size())),
      m_to_render(rotation_to_z_up(view_up(scene))) {
  MYOFEM_PROFILE_SCOPE("render.embedding");
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const auto& spec = scene.surfaces[i];
    Surface surface;
    surface.spec_index = i;
    surface.mesh = embed::load_surface(spec.file, spec.scale);
    surface.embedded = spec.embedded;
    surface.on_joint = !spec.body.empty();
    if (spec.embedded) {
      try {
        // in a scene of several muscles, in its own muscle's mesh (not a neighbour's it may touch)
        const fem::Mesh& mesh = scene.has_muscles() ? scene.muscles[spec.muscle].mesh : scene.mesh;
        surface.first_node = scene.has_muscles() ? scene.muscles[spec.muscle].first_node : 0;
        surface.num_nodes = mesh.num_nodes();
        surface.embedding = embed::SurfaceEmbedding::embed(mesh, surface.mesh, spec.tolerance, spec.file);
      } catch (const InputError& e) {
        throw InputError(scene.file, spec.line, e.reason());  // the scene line that asked for it
      }
    }
    surface.triangles.assign(surface.mesh.triangles.data(), surface.mesh.triangles.data() + surface.mesh.triangles.size());
    if (!spec.embedded) surface.rest = draw(surface, surface.mesh.vertices);
    m_surfaces.push_back(std::move(surface));
  }
  // the fibers' direction through the FFD, for the highlight along them
  const bool fiber_highlight = scene.muscle && scene.render.shading.fiber_highlight > 0.0;
  const std::vector<int> directions = fiber_highlight ? fiber_directions_of_elements(scene) : std::vector<int>{};
  if (fiber_highlight)
    for (Surface& surface : m_surfaces)
      if (surface.embedded) surface.fibers = embed::FiberTangents(surface.embedding, scene.mesh, directions);

  const bool any_embedded = std::any_of(m_surfaces.begin(), m_surfaces.end(), [](const Surface& s) { return s.embedded; });
  if (scene.render.mesh_surface.value_or(!any_embedded)) {
    const std::vector<int> triangles = fem::boundary_triangles(fem::boundary_faces(scene.mesh));
    std::vector<int> local(scene.mesh.num_nodes(), -1);
    for (int node : triangles) local[node] = 0;
    for (int n = 0; n < scene.mesh.num_nodes(); ++n)
      if (local[n] == 0) {
        local[n] = static_cast<int>(m_skin_nodes.size());
        m_skin_nodes.push_back(n);
      }
    m_skin_triangles.resize(static_cast<Eigen::Index>(triangles.size() / 3), 3);
    for (std::size_t k = 0; k < triangles.size(); ++k) m_skin_triangles.data()[k] = local[triangles[k]];
    m_skin_indices.assign(m_skin_triangles.data(), m_skin_triangles.data() + m_skin_triangles.size());
    if (fiber_highlight) {
      std::vector<int> hosts;
      embed::SurfaceEmbedding::Positions natural;
      node_hosts(scene.mesh, directions, m_skin_nodes, hosts, natural);
      m_skin_fibers = embed::FiberTangents(hosts, natural, scene.mesh, directions);
    }
  }

  // the rest geometry frames what the [camera] leaves out
  Eigen::Index num_points = scene.mesh.num_nodes();
  for (const Surface& surface : m_surfaces) num_points += surface.mesh.vertices.rows();
  embed::SurfaceVertices points(num_points, 3);
  points.topRows(scene.mesh.num_nodes()) = scene.mesh.nodes;
  Eigen::Index row = scene.mesh.num_nodes();
  for (const Surface& surface : m_surfaces) {
    points.middleRows(row, surface.mesh.vertices.rows()) = surface.mesh.vertices;
    row += surface.mesh.vertices.rows();
  }
  m_view = frame_view(scene, points, static_cast<double>(scene.render.width) / scene.render.height);
  m_rest_points = std::move(points);
}

embed::SurfaceVertices FrameAssembly::muscle_points(const embed::SurfaceVertices& nodes) const {
  Eigen::Index count = static_cast<Eigen::Index>(m_skin_nodes.size());
  for (const Surface& surface : m_surfaces)
    if (surface.embedded) count += surface.mesh.vertices.rows();
  embed::SurfaceVertices points(count, 3);
  Eigen::Index row = 0;
  for (const Surface& surface : m_surfaces) {
    if (!surface.embedded) continue;
    // each surface rides on its own muscle's nodes (all of them with one muscle)
    const auto own_nodes = nodes.middleRows(surface.first_node, surface.num_nodes);
    points.middleRows(row, surface.mesh.vertices.rows()) = surface.embedding.deform(own_nodes);
    row += surface.mesh.vertices.rows();
  }
  for (int node : m_skin_nodes) points.row(row++) = nodes.row(node);
  return points;
}

embed::SurfaceVertices FrameAssembly::context_points(const Eigen::Isometry3d& joint,
                                                     embed::SurfaceTriangles* triangles) const {
  Eigen::Index count = 0, num_triangles = 0;
  for (const Surface& surface : m_surfaces)
    if (!surface.embedded) {
      count += surface.mesh.vertices.rows();
      num_triangles += surface.mesh.triangles.rows();
    }
  embed::SurfaceVertices points(count, 3);
  if (triangles) triangles->resize(num_triangles, 3);
  Eigen::Index row = 0, triangle = 0;
  for (std::size_t i = 0; i < m_surfaces.size(); ++i) {
    const Surface& surface = m_surfaces[i];
    if (surface.embedded) continue;
    points.middleRows(row, surface.mesh.vertices.rows()) = surface_vertices(i, {}, joint);
    if (triangles) {
      triangles->middleRows(triangle, surface.mesh.triangles.rows()) = surface.mesh.triangles.array() + static_cast<int>(row);
      triangle += surface.mesh.triangles.rows();
    }
    row += surface.mesh.vertices.rows();
  }
  return points;
}

std::vector<Eigen::Vector3f> FrameAssembly::fiber_directions(const embed::FiberTangents& tangents,
                                                             const embed::SurfaceVertices& nodes) const {
  if (tangents.empty()) return {};
  const embed::SurfaceVertices along = tangents.tangents(nodes);
  std::vector<Eigen::Vector3f> out(static_cast<std::size_t>(along.rows()));
  for (Eigen::Index i = 0; i < along.rows(); ++i) out[static_cast<std::size_t>(i)] = to_float(m_to_render * along.row(i).transpose());
  return out;
}

render::SurfaceMesh FrameAssembly::shaded(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles,
                                          const std::vector<std::uint32_t>& indices, const Eigen::Vector3d& color,
                                          double specular) const {
  const auto normals = embed::vertex_normals(vertices, triangles);
  render::SurfaceMesh out;
  out.positions.resize(vertices.rows());
  out.normals.resize(vertices.rows());
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    out.positions[i] = to_float(m_to_render * vertices.row(i).transpose());
    out.normals[i] = to_float(m_to_render * normals.row(i).transpose());
  }
  out.triangles = indices;
  out.color = color.cast<float>();
  out.specular = static_cast<float>(specular);
  return out;
}

embed::SurfaceVertices FrameAssembly::mesh_surface_vertices(const embed::SurfaceVertices& nodes) const {
  embed::SurfaceVertices vertices(static_cast<Eigen::Index>(m_skin_nodes.size()), 3);
  for (std::size_t i = 0; i < m_skin_nodes.size(); ++i) vertices.row(static_cast<Eigen::Index>(i)) = nodes.row(m_skin_nodes[i]);
  return vertices;
}

render::SurfaceMesh FrameAssembly::draw_mesh_surface(const embed::SurfaceVertices& nodes) const {
  return shaded(mesh_surface_vertices(nodes), m_skin_triangles, m_skin_indices, m_scene.render.mesh_color,
                mesh_surface_specular);
}

render::SurfaceMesh FrameAssembly::draw(const Surface& surface, const embed::SurfaceVertices& vertices) const {
  const auto& spec = m_scene.surfaces[surface.spec_index];
  return shaded(vertices, surface.mesh.triangles, surface.triangles, spec.color, spec.specular);
}

embed::SurfaceVertices FrameAssembly::node_positions(const model::TrajectorySample& sample) const {
  const Eigen::VectorXd x = m_reference + sample.displacement;
  return Eigen::Map<const embed::SurfaceVertices>(x.data(), m_scene.mesh.num_nodes(), 3);
}

embed::SurfaceVertices FrameAssembly::surface_vertices(std::size_t index, const embed::SurfaceVertices& nodes,
                                                       const Eigen::Isometry3d& joint) const {
  const Surface& surface = m_surfaces.at(index);
  if (surface.embedded) return surface.embedding.deform(nodes.middleRows(surface.first_node, surface.num_nodes));
  if (surface.on_joint)  // rigid: every vertex by the joint's transform
    return (surface.mesh.vertices * joint.linear().transpose()).rowwise() + joint.translation().transpose();
  return surface.mesh.vertices;
}

Eigen::Isometry3d FrameAssembly::joint_transform(const model::TrajectorySample& sample) const {
  if (!m_scene.joint) return Eigen::Isometry3d::Identity();
  const scene::JointSpec& joint = *m_scene.joint;
  const double angle = joint.coupling == scene::Coupling::dynamic ? sample.joint_angle : model::follow_angle(joint, m_scene.mesh.nodes, sample.displacement);
  return model::hinge_joint(joint).transform(angle);
}

render::Frame FrameAssembly::frame(const model::TrajectorySample& sample) const {
  FrameLook look;
  look.view = m_view;
  return frame(sample, look);
}

render::Frame FrameAssembly::frame(const model::TrajectorySample& sample, const FrameLook& look) const {
  MYOFEM_PROFILE_SCOPE("render.frame_assembly");
  const auto& r = m_scene.render;
  const View& view = look.view;
  render::Frame frame;
  frame.camera.eye = m_to_render * view.eye;
  frame.camera.target = m_to_render * view.target;
  frame.camera.up = m_to_render * view.up;
  frame.camera.fov_y_deg = view.fov_deg;
  if (!m_scene.lights.empty()) {
    frame.lights.clear();
    for (const auto& light : m_scene.lights)
      frame.lights.push_back({m_to_render * light.direction, light.color, light.intensity, light.shadow});
  }
  frame.background = r.background.cast<float>();
  frame.ground = r.ground;
  frame.ground_height = static_cast<float>(view.ground_height);
  frame.ground_color = r.ground_color.cast<float>();
  frame.contact_shadow = r.shading.contact_shadow;
  frame.overlay = look.overlay;

  const embed::SurfaceVertices nodes = node_positions(sample);
  const int num_nodes = m_scene.mesh.num_nodes();

  const Eigen::Isometry3d joint = joint_transform(sample);
  {
    MYOFEM_PROFILE_SCOPE("render.deform");
    const auto highlight = static_cast<float>(r.shading.fiber_highlight);
    for (std::size_t i = 0; i < m_surfaces.size(); ++i) {
      const Surface& surface = m_surfaces[i];
      frame.meshes.push_back(surface.embedded || surface.on_joint ? draw(surface, surface_vertices(i, nodes, joint))
                                                                  : surface.rest);
      if (i < look.surface_colors.size() && !look.surface_colors[i].empty())
        frame.meshes.back().colors = look.surface_colors[i];
      if (!surface.fibers.empty()) {
        frame.meshes.back().fiber_directions = fiber_directions(surface.fibers, nodes);
        frame.meshes.back().fiber_highlight = highlight;
      }
    }
    if (draws_mesh_surface()) {
      frame.meshes.push_back(draw_mesh_surface(nodes));
      frame.meshes.back().colors = look.mesh_surface_colors;
      if (!m_skin_fibers.empty()) {
        frame.meshes.back().fiber_directions = fiber_directions(m_skin_fibers, nodes);
        frame.meshes.back().fiber_highlight = highlight;
      }
    }
  }

  // the paper's arrows: direction of the applied nodal force, fixed length or scaled
  if (r.arrows) {
    MYOFEM_PROFILE_SCOPE("render.arrows");
    const double arrow_length = r.arrow_length.value_or(arrow_length_per_radius * m_view.radius);
    const Eigen::VectorXd& forces = sample.force;
    double largest = 0.0;
    for (int n = 0; n < num_nodes; ++n) largest = std::max(largest, forces.segment<3>(3 * n).norm());
    for (int n = 0; n < num_nodes; ++n) {
      const Eigen::Vector3d f = forces.segment<3>(3 * n);
      if (f.norm() <= 1e-9 * largest || f.norm() == 0.0) continue;
      const Eigen::Vector3d arrow = r.arrow_scale > 0.0 ? Eigen::Vector3d(r.arrow_scale * f) : Eigen::Vector3d(arrow_length * f.normalized());
      frame.arrows.push_back({to_float(m_to_render * nodes.row(n).transpose()), to_float(m_to_render * arrow)});
    }
    frame.arrow_color = r.arrow_color.cast<float>();
    frame.arrow_radius = static_cast<float>(r.arrow_radius.value_or(arrow_radius_per_length * arrow_length));
  }

  // FEM wireframe: every element edge as its two halves through the mid node
  if (r.wireframe) {
    const auto& elements = m_scene.mesh.elements;
    for (int e = 0; e < m_scene.mesh.num_elements(); ++e)
      for (const auto& edge : fem::hex20::edges)
        for (auto [a, b] : {std::pair{edge.first, edge.mid}, std::pair{edge.mid, edge.second}})
          frame.wireframe_lines.emplace_back(to_float(m_to_render * nodes.row(elements(e, a)).transpose()),
                                             to_float(m_to_render * nodes.row(elements(e, b)).transpose()));
    frame.wireframe_color = r.wireframe_color.cast<float>();
  }
  return frame;
}

}  // namespace myofem::app
