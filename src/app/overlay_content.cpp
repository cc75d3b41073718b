#include "app/overlay_content.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scene/dynamics.hpp"
#include "util/errors.hpp"

namespace myofem::app {

OverlayContent::OverlayContent(const scene::Scene& scene, const scene::Model& model)
    : m_scene(scene), m_model(model), m_enabled(scene.render.overlay.enabled) {
  const scene::OverlaySpec& spec = scene.render.overlay;
  m_column = spec.plot;
  if (m_column.empty()) m_column = model.measured_tendon >= 0 ? "force_dyn" : scene.muscle ? "activation" : "none";
  auto refuse = [&](const std::string& why) {
    throw InputError(scene.file, spec.line, "[render] overlay_plot: '" + m_column + "' " + why);
  };
  if (m_column == "force_dyn" && model.measured_tendon < 0) refuse("needs a [[tendon]] with measure = true");
  if (m_column == "elbow_angle_deg" && !scene.joint) refuse("needs a [joint]");
  if (m_column == "penetration_cm" && !model.contact) refuse("needs a [[collider]]");
  if (!spec.nset.empty()) m_nset = *scene.mesh.find_node_set(spec.nset);

  m_plot.units = m_column == "force_dyn" ? "dyne" : m_column == "elbow_angle_deg" ? "deg" : m_column == "activation" ? "" : "cm";
  m_plot.label = m_column == "force_dyn"         ? "muscle force"
                 : m_column == "activation"      ? "activation"
                 : m_column == "elbow_angle_deg" ? "elbow angle"
                 : m_column == "penetration_cm"  ? "penetration"
                                                 : "mean " + m_column + " of " + spec.nset;
}

double OverlayContent::value(const solve::TrajectorySample& sample) const {
  const fem::Mesh& mesh = m_scene.mesh;
  auto positions = [&] {
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(mesh.nodes.data(), mesh.nodes.size()) + sample.displacement);
  };
  if (m_column == "force_dyn") return m_model.tendons.reaction(m_model.measured_tendon, positions(), sample.time).norm();
  if (m_column == "activation") return sample.activation;
  if (m_column == "elbow_angle_deg") {
    const scene::JointSpec& joint = *m_scene.joint;
    const double angle = joint.dynamic ? sample.joint_angle : scene::follow_angle(joint, mesh.nodes, sample.displacement);
    return angle * 180.0 / M_PI;
  }
  if (m_column == "penetration_cm") {
    double deepest = 0.0;
    for (const auto& p : m_model.contact->penetrations(positions())) deepest = std::max({deepest, p.nodes, p.vertices});
    return deepest;
  }
  const int component = m_column == "ux" ? 0 : m_column == "uy" ? 1 : 2;
  double sum = 0.0;
  for (int n : m_nset) sum += sample.displacement[3 * n + component];
  return m_nset.empty() ? 0.0 : sum / static_cast<double>(m_nset.size());
}

void OverlayContent::set_clip(const std::vector<solve::TrajectorySample>& samples) {
  if (!plots() || samples.empty()) return;
  m_plot.times.clear();
  m_plot.values.clear();
  for (const solve::TrajectorySample& sample : samples) {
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

render::Overlay OverlayContent::at(const solve::TrajectorySample& sample) const {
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
