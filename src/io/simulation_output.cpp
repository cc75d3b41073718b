#include "io/simulation_output.hpp"

#include <cmath>

namespace myofem::io {

CsvTable probe_table(const model::SimulationProbe& probe) {
  std::vector<std::string> columns = {"time_s", "force_dyn", "activation"};
  if (probe.reads_joint_angle()) columns.emplace_back("elbow_angle_deg");
  if (probe.reads_node_set()) columns.insert(columns.end(), {"ux", "uy", "uz"});
  if (probe.reads_penetration()) columns.emplace_back("penetration_cm");
  return CsvTable(std::move(columns));
}

void add_reading(CsvTable& table, const model::ProbeReading& r) {
  table.cell(r.time).cell(r.muscle_force).cell(r.activation);
  if (r.joint_angle) table.cell(*r.joint_angle * 180.0 / M_PI);
  if (r.node_set_displacement) table.cells(*r.node_set_displacement);
  if (r.penetration) table.cell(*r.penetration);
  table.end_row();
}

CsvTable nodal_displacement_table(const fem::Mesh& mesh) {
  std::vector<std::string> columns = {"time_s"};
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const std::string id = std::to_string(mesh.node_ids[n]);
    columns.insert(columns.end(), {"ux_" + id, "uy_" + id, "uz_" + id});
  }
  return CsvTable(std::move(columns));
}

void add_nodal_displacement(CsvTable& table, double time, const Eigen::VectorXd& displacement) {
  table.cell(time).cells(displacement).end_row();
}

}  // namespace myofem::io
