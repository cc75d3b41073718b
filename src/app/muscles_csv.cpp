#include "app/muscles_csv.hpp"

#include <cmath>
#include <sstream>

#include "util/atomic_file.hpp"
#include "util/number_format.hpp"
#include "util/errors.hpp"

namespace myofem::app {

solve::IntegratorStats write_muscles_csv(const scene::Scene& scene, const model::Dynamics& integrated,
                                         const std::vector<int>& set_nodes, const std::string& csv_path,
                                         const std::string& displacements_path) {
  const model::MusclesDynamics& dynamics = *integrated.muscles();
  std::vector<int> measured, active;
  for (int i = 0; i < dynamics.num_muscles(); ++i) {
    if (dynamics.measures(i)) measured.push_back(i);
    if (scene.muscles[i].fibers) active.push_back(i);
  }
  std::ostringstream rows;
  rows << "time_s";
  for (int i : measured) rows << ",force_dyn_" << scene.muscles[i].name;
  for (int i : active) rows << ",activation_" << scene.muscles[i].name;
  rows << (dynamics.has_joint() ? ",elbow_angle_deg" : "") << (set_nodes.empty() ? "" : ",ux,uy,uz")
       << ",muscle_penetration_cm\n";
  std::ostringstream nodal_rows;
  if (!displacements_path.empty()) {
    nodal_rows << "time_s";
    for (const scene::MuscleEntry& m : scene.muscles)
      for (int n = 0; n < m.mesh.num_nodes(); ++n) {
        const std::string id = m.name + "_" + std::to_string(m.mesh.node_ids[n]);
        nodal_rows << ",ux_" << id << ",uy_" << id << ",uz_" << id;
      }
    nodal_rows << '\n';
  }
  auto write = [&] {
    if (!csv_path.empty()) write_file_atomically(csv_path, [&](std::ostream& csv) { csv << rows.str(); });
    if (!displacements_path.empty())
      write_file_atomically(displacements_path, [&](std::ostream& csv) { csv << nodal_rows.str(); });
  };
  solve::IntegratorStats stats;
  try {
    stats = integrated.integrate(
        scene.simulation.integrator, scene.simulation.duration, scene.simulation.output_interval,
        [&](double t, const Eigen::VectorXd& state, const Eigen::VectorXd& velocity) {
          rows << format_number(t);
          for (int i : measured) rows << ',' << format_number(dynamics.measured_force(i, t, state, velocity));
          for (int i : active) rows << ',' << format_number(dynamics.activation(i, t));
          if (dynamics.has_joint()) rows << ',' << format_number(dynamics.joint_angle(state) * 180.0 / M_PI);
          const Eigen::VectorXd full = dynamics.full(state);
          if (!set_nodes.empty()) {
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (int n : set_nodes) mean += full.segment<3>(3 * n);
            mean /= static_cast<double>(set_nodes.size());
            rows << ',' << format_number(mean.x()) << ',' << format_number(mean.y()) << ',' << format_number(mean.z());
          }
          rows << ',' << format_number(dynamics.penetration(state));
          rows << '\n';
          if (!displacements_path.empty()) {
            nodal_rows << format_number(t);
            for (Eigen::Index i = 0; i < full.size(); ++i) nodal_rows << ',' << format_number(full[i]);
            nodal_rows << '\n';
          }
        });
  } catch (const SolverError&) {
    write();
    throw;
  }
  write();
  return stats;
}

}  // namespace myofem::app
