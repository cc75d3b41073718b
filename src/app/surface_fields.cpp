#include "app/surface_fields.hpp"

#include <algorithm>
#include <cmath>

#include "fem/nodal_stress.hpp"
#include "muscle/nodal_fiber_field.hpp"
#include "render/color_map.hpp"
#include "util/errors.hpp"

namespace myofem::app {

namespace {

std::optional<fem::NonlinearModel> material_model(scene::MaterialModel model) {
  switch (model) {
    case scene::MaterialModel::corotational: return fem::NonlinearModel::corotational;
    case scene::MaterialModel::neo_hookean: return fem::NonlinearModel::neo_hookean;
    case scene::MaterialModel::linear: break;
  }
  return std::nullopt;
}

render::ColorMapKind to_render(scene::ColorMap map) {
  switch (map) {
    case scene::ColorMap::magma: return render::ColorMapKind::magma;
    case scene::ColorMap::coolwarm: return render::ColorMapKind::coolwarm;
    case scene::ColorMap::viridis: break;
  }
  return render::ColorMapKind::viridis;
}

}  // namespace

SurfaceFields::SurfaceFields(const scene::Scene& scene, const FrameAssembly& assembly, const model::Model& model)
    : m_scene(scene), m_assembly(assembly), m_model(model), m_spec(scene.render.field) {
  using scene::ColorBy;
  const bool fiber_field = m_spec.field == ColorBy::fiber_stretch || m_spec.field == ColorBy::fiber_force ||
                           m_spec.field == ColorBy::activation;
  if (fiber_field && (!model.fibers || !scene.muscle))
    throw InputError(scene.file, m_spec.line,
                     std::string("[render] color_by: '") + std::string(choice_name(m_spec.field)) + "' needs a [muscle]");
  if (m_spec.range) m_range = *m_spec.range;
  if (m_spec.field == ColorBy::fiber_stretch && !m_spec.range) m_range = {0.9, 1.1};
  if (scene.muscle) {
    std::vector<char> in_muscle(scene.mesh.num_nodes(), 0);
    for (int e : scene.muscle->elements)
      for (int a = 0; a < fem::hex20::num_nodes; ++a) in_muscle[scene.mesh.elements(e, a)] = 1;
    for (int n = 0; n < scene.mesh.num_nodes(); ++n)
      if (in_muscle[n]) m_muscle_nodes.push_back(n);
  }
}

Eigen::VectorXd SurfaceFields::nodal(const model::TrajectorySample& sample) const {
  using scene::ColorBy;
  const fem::Mesh& mesh = m_scene.mesh;
  Eigen::VectorXd values = Eigen::VectorXd::Zero(mesh.num_nodes());
  switch (m_spec.field) {
    case ColorBy::none: break;
    case ColorBy::activation:
      for (int n : m_muscle_nodes) values[n] = sample.activation;
      break;
    case ColorBy::displacement:
      for (int n = 0; n < mesh.num_nodes(); ++n) values[n] = sample.displacement.segment<3>(3 * n).norm();
      break;
    case ColorBy::von_mises:
      values = fem::nodal_von_mises(mesh, m_scene.material, material_model(m_scene.material_model), sample.displacement);
      break;
    case ColorBy::fiber_stretch:
    case ColorBy::fiber_force: {
      const std::vector<muscle::Fiber>& fibers = m_model.fibers->fibers();
      Eigen::VectorXd per_fiber(static_cast<Eigen::Index>(fibers.size()));
      for (std::size_t i = 0; i < fibers.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        const muscle::Fiber& fiber = fibers[i];
        if (m_spec.field == ColorBy::fiber_force) {
          per_fiber[k] = k < sample.fiber_force.size() ? sample.fiber_force[k] / fiber.max_force : 0.0;
        } else {
          const Eigen::Vector3d a = mesh.nodes.row(fiber.node_a).transpose() + sample.displacement.segment<3>(3 * fiber.node_a);
          const Eigen::Vector3d b = mesh.nodes.row(fiber.node_b).transpose() + sample.displacement.segment<3>(3 * fiber.node_b);
          per_fiber[k] = (b - a).norm() / fiber.rest_length;
        }
      }
      values = muscle::nodal_fiber_field(mesh, fibers, per_fiber, m_scene.muscle->elements);
      break;
    }
  }
  return values;
}

Eigen::VectorXd SurfaceFields::surface_values(long index, const Eigen::VectorXd& nodal) const {
  if (index < 0) {
    const std::vector<int>& nodes = m_assembly.mesh_surface_nodes();
    Eigen::VectorXd values(static_cast<Eigen::Index>(nodes.size()));
    for (std::size_t i = 0; i < nodes.size(); ++i) values[static_cast<Eigen::Index>(i)] = nodal[nodes[i]];
    return values;
  }
  return m_assembly.embedding(static_cast<std::size_t>(index)).interpolation() * nodal;
}

void SurfaceFields::fit_range(const std::vector<model::TrajectorySample>& samples) {
  if (!needs_clip() || samples.empty()) return;
  double high = 0.0, farthest_from_one = 0.0;
  for (const model::TrajectorySample& sample : samples) {
    const Eigen::VectorXd values = nodal(sample);
    for (long index = -1; index < static_cast<long>(m_assembly.num_surfaces()); ++index) {
      if (index >= 0 && !m_assembly.is_embedded(static_cast<std::size_t>(index))) continue;
      const Eigen::VectorXd shown = surface_values(index, values);
      if (shown.size() == 0) continue;
      high = std::max(high, shown.maxCoeff());
      farthest_from_one = std::max(farthest_from_one, (shown.array() - 1.0).abs().maxCoeff());
    }
  }
  if (m_spec.field == scene::ColorBy::fiber_stretch) {
    const double d = std::max(farthest_from_one, 1e-4);
    m_range = {1.0 - d, 1.0 + d};
  } else {
    m_range = {0.0, high > 0.0 ? high : 1.0};  // the others are not negative (interpolation may dip below 0)
  }
}

void SurfaceFields::paint(const model::TrajectorySample& sample, FrameLook& look) const {
  if (!active()) return;
  const Eigen::VectorXd values = nodal(sample);
  const render::ColorMapKind map = color_bar().map;
  const double span = m_range[1] - m_range[0];
  auto colors = [&](const Eigen::VectorXd& shown) {
    std::vector<Eigen::Vector3f> out(static_cast<std::size_t>(shown.size()));
    for (Eigen::Index i = 0; i < shown.size(); ++i)
      out[static_cast<std::size_t>(i)] = render::map_color(map, (shown[i] - m_range[0]) / span);
    return out;
  };
  look.surface_colors.assign(m_assembly.num_surfaces(), {});
  for (std::size_t i = 0; i < m_assembly.num_surfaces(); ++i)
    if (m_assembly.is_embedded(i)) look.surface_colors[i] = colors(surface_values(static_cast<long>(i), values));
  if (m_assembly.draws_mesh_surface()) look.mesh_surface_colors = colors(surface_values(-1, values));
  if (m_spec.color_bar) look.overlay.color_bar = color_bar();
}

render::ColorBar SurfaceFields::color_bar() const {
  using scene::ColorBy;
  render::ColorBar bar;
  const scene::ColorMap map =
      m_spec.map.value_or(m_spec.field == ColorBy::fiber_stretch ? scene::ColorMap::coolwarm
                                                                      : scene::ColorMap::viridis);
  bar.map = to_render(map);
  bar.low = m_range[0];
  bar.high = m_range[1];
  switch (m_spec.field) {
    case ColorBy::none: break;
    case ColorBy::activation: bar.label = "activation"; break;
    case ColorBy::fiber_stretch: bar.label = "fiber stretch", bar.units = "l/l0"; break;
    case ColorBy::fiber_force: bar.label = "fiber force", bar.units = "F/F0"; break;
    case ColorBy::von_mises: bar.label = "von Mises stress", bar.units = "dyne/cm^2"; break;
    case ColorBy::displacement: bar.label = "displacement", bar.units = "cm"; break;
  }
  return bar;
}

}  // namespace myofem::app
