#include "app/overlay_content.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/dynamics.hpp"
#include "util/errors.hpp"

namespace myofem::app {

scene::OverlayPlot overlay_column(const scene::Scene& scene) {
  using P = scene::OverlayPlot;
  if (scene.render.overlay.plot) return *scene.render.overlay.plot;
  return scene.measured_tendon >= 0 ? P::force_dyn : scene.muscle ? P::activation : P::none;
}

OverlayContent::OverlayContent(const scene::Scene& scene, const model::Model& model)
    : m_scene(scene), m_model(model), m_enabled(scene.render.overlay.enabled), m_column(overlay_column(scene)) {
  using P = scene::OverlayPlot;
  const scene::OverlaySpec& spec = scene.render.overlay;
  const std::string name(choice_name(m_column));
  auto refuse = [&](const std::string& why) {
    throw InputError(scene.file, spec.line, "[render] overlay_plot: '" + name + "' " + why);
  };
  if (m_column == P::force_dyn && model.measured_tendon < 0) refuse("needs a [[tendon]] with measure = true");
  if (m_column == P::elbow_angle_deg && !scene.joint) refuse("needs a [joint]");
  if (m_column == P::penetration_cm && !model.contact) refuse("needs a [[collider]]");
  if (!spec.nset.empty()) m_nset = *scene.mesh.find_node_set(spec.nset);

  switch (m_column) {
    case P::force_dyn: m_plot.label = "muscle force", m_plot.units = "dyne"; break;
    case P::activation: m_plot.label = "activation"; break;
    case P::elbow_angle_deg: m_plot.label = "elbow angle", m_plot.units = "deg"; break;
    case P::penetration_cm: m_plot.label = "penetration", m_plot.units = "cm"; break;
    case P::ux:
    case P::uy:
    case P::uz: m_plot.label = "mean " + name + " of " + spec.nset, m_plot.units = "cm"; break;
    case P::none: break;
  }
}

double OverlayContent::value(const model::TrajectorySample& sample) const {
  using P = scene::OverlayPlot;
  const fem::Mesh& mesh = m_scene.mesh;
  auto positions = [&] {
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(mesh.nodes.data(), mesh.nodes.size()) + sample.displacement);
  };
  switch (m_column) {
    case P::force_dyn: return m_model.tendons.reaction(m_model.measured_tendon, positions(), sample.time).norm();
    case P::activation: return sample.activation;
    case P::elbow_angle_deg: {
      const scene::JointSpec& joint = *m_scene.joint;
      const double angle = joint.coupling == scene::Coupling::dynamic
                               ? sample.joint_angle
                               : model::follow_angle(joint, mesh.nodes, sample.displacement);
      return angle * 180.0 / M_PI;
    }
    case P::penetration_cm: {
      double deepest = 0.0;
      for (const auto& p : m_model.contact->penetrations(positions())) deepest = std::max({deepest, p.nodes, p.vertices});
      return deepest;
    }
    case P::ux:
    case P::uy:
    case P::uz: {
      const int component = m_column == P::ux ? 0 : m_column == P::uy ? 1 : 2;
      double sum = 0.0;
      for (int n : m_nset) sum += sample.displacement[3 * n + component];
      return m_nset.empty() ? 0.0 : sum / static_cast<double>(m_nset.size());
    }
    case P::none: break;
  }
  return 0.0;
}

void OverlayContent::set_clip(const std::vector<model::TrajectorySample>& samples) {
  if (!plots() || samples.empty()) return;
  m_plot.times.clear();
  m_plot.values.clear();
  for (const model::TrajectorySample& sample : samples) {
    m_plot.times.push_back(sample.time);
    m_plot.values.push_back(value(sample));
  }
  // the axis from zero (or below) to the largest value, with a little room
  const auto [smallest, largest] = std::minmax_element(m_plot.values.begin(), m_plot.values.end());
  double low = std::min(*smallest, 0.0), high = std::max(*largest, 0.0);
  if (!(high > low)) high = low + 1.0;
  const double room = 0.08 * (high - low);
  m_plot.low = low < 0.0 ? low - room : low;
  m_plot.high = high > 0.0 ? high + room : high;
}

render::Overlay OverlayContent::at(const model::TrajectorySample& sample) const {
  render::Overlay overlay;
  if (!m_enabled) return overlay;
  char line[64];
  std::snprintf(line, sizeof line, "t = %.3f s", sample.time);
  overlay.lines.push_back(line);
  if (m_scene.muscle) {
    std::snprintf(line, sizeof line, "activation %.2f", sample.activation);
    overlay.lines.push_back(line);
  }
  if (plots() && !m_plot.times.empty()) {
    overlay.plot = m_plot;
    overlay.plot->cursor_time = sample.time;
  }
  return overlay;
}

}  // namespace myofem::app
