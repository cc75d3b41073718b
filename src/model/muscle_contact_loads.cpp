#include "model/muscle_contact_loads.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "contact/deformed_boundary.hpp"

namespace myofem::model {

CorrectionLoads muscle_contact_loads(const MultiMuscleSystem& system, const Eigen::VectorXd& state) {
  CorrectionLoads out;
  out.loads.resize(system.size(), 0);
  if (!system.contact()) return out;
  const contact::MuscleContact& contact = *system.contact();
  const Eigen::VectorXd x = system.positions(state);
  const double margin = contact.law().margin;

  // each body's boundary in its shape at the state
  const auto& bodies = contact.bodies();
  std::vector<contact::DeformedBoundary> boundaries;
  boundaries.reserve(bodies.size());
  for (const contact::ContactBody& body : bodies) {
    boundaries.emplace_back(body.faces, body.rest_positions);
    boundaries.back().refit(x.segment(3 * body.first_node, body.rest_positions.size()));
  }
  // a combined node's free DOFs in the system's state (-1 fixed)
  const auto free_dof = [&](int muscle, int node, int d) {
    const int local = system.muscle(muscle).body().dofs().free_index(3 * node + d);
    return local < 0 ? -1 : system.dof_offset(muscle) + local;
  };

  for (std::size_t a = 0; a < bodies.size(); ++a)
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (a == b) continue;
      const int first = bodies[a].first_node;
      std::vector<std::pair<double, int>> near;  // (distance to b, a's own node)
      double closest = 1e300;
      for (int node : boundaries[a].nodes()) {
        const double d = boundaries[b].closest(x.segment<3>(3 * (first + node))).distance;
        closest = std::min(closest, d);
        near.emplace_back(d, node);
      }
      Eigen::VectorXd load = Eigen::VectorXd::Zero(system.size());
      const double band = closest + 2.0 * margin;
      for (const auto& [d, node] : near) {
        if (d > band) continue;
        const Eigen::Vector3d p = x.segment<3>(3 * (first + node));
        const Eigen::Vector3d normal = boundaries[b].distance(p, boundaries[b].closest(p), false).normal;
        for (int k = 0; k < 3; ++k) {
          const int dof = free_dof(static_cast<int>(a), node, k);
          if (dof >= 0) load[dof] += normal[k];
        }
      }
      if (!(load.squaredNorm() > 0.0)) continue;
      out.loads.conservativeResize(Eigen::NoChange, out.loads.cols() + 1);
      out.loads.col(out.loads.cols() - 1) = load;
      out.names.push_back("muscle contact: '" + bodies[a].name + "' off '" + bodies[b].name + "'");
    }
  return out;
}

}  // namespace myofem::model
