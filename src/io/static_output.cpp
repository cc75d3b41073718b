#include "io/static_output.hpp"

#include <cmath>

#include "util/number_format.hpp"

namespace myofem::io {

CsvTable static_displacement_table(const fem::Mesh& mesh, const Eigen::VectorXd& displacement) {
  CsvTable csv({"node", "x", "y", "z", "ux", "uy", "uz"});
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    csv.cell(mesh.node_ids[n]);
    for (int d = 0; d < 3; ++d) csv.cell(mesh.nodes(n, d));
    csv.cells(displacement.segment<3>(3 * n)).end_row();
  }
  return csv;
}

void write_static_report(const model::Model& model, const model::StaticSolution& solution, std::ostream& log) {
  const fem::Mesh& mesh = model.body->mesh();
  const Eigen::VectorXd& u = solution.displacement;
  int largest = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (u.segment<3>(3 * n).stableNorm() > u.segment<3>(3 * largest).stableNorm()) largest = n;
  log << "static: " << mesh.num_nodes() << " nodes, " << model.body->dofs().num_free()
      << " free dofs; largest displacement " << format_number(u.segment<3>(3 * largest).stableNorm())
      << " cm at node " << mesh.node_ids[largest] << "\n";
  if (solution.joint_angle)
    log << "static: [joint] '" << model.joint->name << "' at " << format_number(*solution.joint_angle * 180.0 / M_PI)
        << " deg (" << (model.joint->dynamic ? "held by the muscle" : "following the muscle's end") << ")\n";
  for (const model::ColliderPenetration& c : solution.penetrations) {
    log << "contact '" << c.name << "': deepest penetration " << format_number(c.depth.nodes) << " cm (nodes)";
    if (c.with_surfaces) log << ", " << format_number(c.depth.vertices) << " cm (surface vertices)";
    log << ", closest distance " << format_number(c.depth.closest_distance) << " cm\n";
  }
}

}  // namespace myofem::io
