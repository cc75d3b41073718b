#include "muscle/nodal_fiber_field.hpp"

#include <stdexcept>

#include "fem/hex20.hpp"

namespace myofem::muscle {

Eigen::VectorXd nodal_fiber_field(const fem::Mesh& mesh, const std::vector<Fiber>& fibers,
                                  const Eigen::VectorXd& per_fiber, const std::vector<int>& muscle_elements) {
  if (per_fiber.size() != static_cast<Eigen::Index>(fibers.size()))
    throw std::invalid_argument("nodal fiber field: one value per fiber expected");
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(mesh.num_nodes());
  Eigen::VectorXi count = Eigen::VectorXi::Zero(mesh.num_nodes());
  for (std::size_t i = 0; i < fibers.size(); ++i)
    for (int node : {fibers[i].node_a, fibers[i].node_b}) {
      sum[node] += per_fiber[static_cast<Eigen::Index>(i)];
      ++count[node];
    }
  Eigen::VectorXd field = Eigen::VectorXd::Zero(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (count[n] > 0) field[n] = sum[n] / count[n];

  // the mid-edge nodes across the fibers: their edge's corners, over every muscle element at them
  Eigen::VectorXd across = Eigen::VectorXd::Zero(mesh.num_nodes());
  Eigen::VectorXi num_across = Eigen::VectorXi::Zero(mesh.num_nodes());
  for (int element : muscle_elements)
    for (const auto& edge : fem::hex20::edges) {
      const int mid = mesh.elements(element, edge.mid);
      if (count[mid] > 0) continue;
      const int first = mesh.elements(element, edge.first), second = mesh.elements(element, edge.second);
      across[mid] += 0.5 * (field[first] + field[second]);
      ++num_across[mid];
    }
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (num_across[n] > 0) field[n] = across[n] / num_across[n];
  return field;
}

}  // namespace myofem::muscle
