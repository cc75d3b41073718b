#include "fem/element_matrices.hpp"

namespace myofem::fem {

namespace {

/// Strain-displacement matrix B (6 x 60), engineering shear strains.
using StrainDisplacement = Eigen::Matrix<double, 6, hex20::num_dofs>;

void strain_displacement(const hex20::ShapeGradients& grad, StrainDisplacement& b) {
  b.setZero();
  for (int a = 0; a < hex20::num_nodes; ++a) {
    const int c = 3 * a;
    b(0, c + 0) = grad(a, 0);
    b(1, c + 1) = grad(a, 1);
    b(2, c + 2) = grad(a, 2);
    b(3, c + 0) = grad(a, 1);
    b(3, c + 1) = grad(a, 0);
    b(4, c + 1) = grad(a, 2);
    b(4, c + 2) = grad(a, 1);
    b(5, c + 0) = grad(a, 2);
    b(5, c + 2) = grad(a, 0);
  }
}

/// Scalar mass-like matrix sum_q N N^T det(J) w (20 x 20).
Eigen::Matrix<double, hex20::num_nodes, hex20::num_nodes> scalar_mass(
    const std::vector<PointShape>& shapes) {
  Eigen::Matrix<double, hex20::num_nodes, hex20::num_nodes> m =
      Eigen::Matrix<double, hex20::num_nodes, hex20::num_nodes>::Zero();
  for (const auto& s : shapes) m.noalias() += s.volume_weight * s.values * s.values.transpose();
  return m;
}

}  // namespace

void element_stiffness(const std::vector<PointShape>& shapes, const ElasticityMatrix& elasticity,
                       hex20::ElementMatrix& stiffness) {
  stiffness.setZero();
  StrainDisplacement b;
  Eigen::Matrix<double, 6, hex20::num_dofs> db;
  for (const auto& s : shapes) {
    strain_displacement(s.spatial_gradients, b);
    db.noalias() = s.volume_weight * elasticity * b;
    stiffness.noalias() += b.transpose() * db;
  }
  // symmetric by construction; remove round-off asymmetry so solvers see it exactly
  stiffness = 0.5 * (stiffness + stiffness.transpose()).eval();
}

void element_consistent_mass(const std::vector<PointShape>& shapes, double density,
                             hex20::ElementMatrix& mass) {
  const auto m = scalar_mass(shapes);
  mass.setZero();
  for (int a = 0; a < hex20::num_nodes; ++a)
    for (int b = 0; b < hex20::num_nodes; ++b)
      for (int d = 0; d < hex20::dim; ++d) mass(3 * a + d, 3 * b + d) = density * m(a, b);
}

void element_lumped_mass(const std::vector<PointShape>& shapes, double density,
                         hex20::ElementVector& lumped) {
  const auto m = scalar_mass(shapes);
  const double total = density * m.sum();
  const double trace = density * m.trace();
  for (int a = 0; a < hex20::num_nodes; ++a)
    for (int d = 0; d < hex20::dim; ++d) lumped[3 * a + d] = total * density * m(a, a) / trace;
}

void element_body_force(const std::vector<PointShape>& shapes, double density,
                        const Eigen::Vector3d& acceleration, hex20::ElementVector& force) {
  force.setZero();
  for (const auto& s : shapes)
    for (int a = 0; a < hex20::num_nodes; ++a)
      force.segment<3>(3 * a) += density * s.volume_weight * s.values[a] * acceleration;
}

double element_volume(const std::vector<PointShape>& shapes) {
  double volume = 0.0;
  for (const auto& s : shapes) volume += s.volume_weight;
  return volume;
}

}  // namespace myofem::fem
