#include "fem/nonlinear_element.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fem/element_matrices.hpp"

namespace myofem::fem {

namespace {

using StrainDisplacement = Eigen::Matrix<double, 6, hex20::num_dofs>;
using NodeStack = Eigen::Matrix<double, hex20::num_dofs, 3>;  // 60 x 3

/// F = I + u^T dN/dX.
Eigen::Matrix3d deformation_gradient(const hex20::NodeCoords& displacement,
                                     const hex20::ShapeGradients& gradients) {
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f.noalias() += displacement.transpose() * gradients;
  return f;
}

/// Green-Lagrange B_L: dE_voigt = B_L du (engineering shears), dE = sym(F^T dF).
void nonlinear_strain_displacement(const Eigen::Matrix3d& f, const hex20::ShapeGradients& g,
                                   StrainDisplacement& b) {
  for (int a = 0; a < hex20::num_nodes; ++a)
    for (int i = 0; i < hex20::dim; ++i) {
      const int c = 3 * a + i;
      b(0, c) = f(i, 0) * g(a, 0);
      b(1, c) = f(i, 1) * g(a, 1);
      b(2, c) = f(i, 2) * g(a, 2);
      b(3, c) = f(i, 0) * g(a, 1) + f(i, 1) * g(a, 0);
      b(4, c) = f(i, 1) * g(a, 2) + f(i, 2) * g(a, 1);
      b(5, c) = f(i, 0) * g(a, 2) + f(i, 2) * g(a, 0);
    }
}

/// [v]_x, the matrix with [v]_x w = v x w.
Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0;
  return m;
}

/// min det F over the integration points.
double min_jacobian(const std::vector<PointShape>& shapes, const hex20::NodeCoords& displacement) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& s : shapes)
    smallest = std::min(smallest, deformation_gradient(displacement, s.spatial_gradients).determinant());
  return smallest;
}

}  // namespace

bool polar_decomposition(const Eigen::Matrix3d& deformation_gradient, Eigen::Matrix3d& rotation,
                         Eigen::Matrix3d& left_stretch) {
  if (!(deformation_gradient.determinant() > 0.0)) return false;
  // C = Q diag(lambda) Q^T, U^-1 = Q diag(lambda^-1/2) Q^T, R = F U^-1
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(deformation_gradient.transpose() *
                                                             deformation_gradient);
  const Eigen::Vector3d inv_stretch = eigen.eigenvalues().cwiseSqrt().cwiseInverse();
  const Eigen::Matrix3d& q = eigen.eigenvectors();
  rotation.noalias() = deformation_gradient * q * inv_stretch.asDiagonal() * q.transpose();
  left_stretch.noalias() = deformation_gradient * rotation.transpose();
  left_stretch = 0.5 * (left_stretch + left_stretch.transpose()).eval();
  return true;
}

double neo_hookean_element(const std::vector<PointShape>& shapes, const NeoHookean& law,
                           const hex20::NodeCoords& displacement, hex20::ElementVector& force,
                           hex20::ElementMatrix* tangent) {
  force.setZero();
  if (tangent) tangent->setZero();
  StrainDisplacement b;
  Eigen::Matrix<double, 6, hex20::num_dofs> db;
  Eigen::Matrix<double, hex20::num_nodes, hex20::num_nodes> geometric;
  Eigen::Matrix3d stress;
  VoigtMatrix material;
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& s : shapes) {
    const hex20::ShapeGradients& g = s.spatial_gradients;
    const Eigen::Matrix3d f = deformation_gradient(displacement, g);
    if (!neo_hookean_stress(law, f, stress)) return f.determinant();
    smallest = std::min(smallest, f.determinant());
    nonlinear_strain_displacement(f, g, b);
    force.noalias() += s.volume_weight * (b.transpose() * to_voigt(stress));
    if (!tangent) continue;

    // material part B^T C B and geometric part (G S G^T) (x) I_3
    neo_hookean_tangent(law, f, material);
    db.noalias() = s.volume_weight * material * b;
    tangent->noalias() += b.transpose() * db;
    geometric.noalias() = s.volume_weight * g * stress * g.transpose();
    for (int a = 0; a < hex20::num_nodes; ++a)
      for (int c = 0; c < hex20::num_nodes; ++c)
        for (int i = 0; i < hex20::dim; ++i) (*tangent)(3 * a + i, 3 * c + i) += geometric(a, c);
  }
  // symmetric by construction; remove round-off asymmetry
  if (tangent) *tangent = 0.5 * (*tangent + tangent->transpose()).eval();
  return smallest;
}

CorotationalElement make_corotational_element(const hex20::NodeCoords& coords,
                                              const std::vector<PointShape>& shapes,
                                              const ElasticityMatrix& elasticity) {
  CorotationalElement element;
  element_stiffness(shapes, elasticity, element.stiffness);
  element.reference_coords = coords;
  hex20::ShapeGradients natural;
  hex20::shape_gradients(Eigen::Vector3d::Zero(), natural);
  const Eigen::Matrix3d jacobian = isoparametric_jacobian(coords, natural);
  element.centre_gradients.noalias() = natural * jacobian.inverse();
  return element;
}

double corotational_element(const CorotationalElement& element,
                            const std::vector<PointShape>& shapes,
                            const hex20::NodeCoords& displacement, hex20::ElementVector& force,
                            hex20::ElementMatrix* tangent) {
  // rotation of the centre deformation gradient
  const Eigen::Matrix3d f_centre = deformation_gradient(displacement, element.centre_gradients);
  const double smallest = std::min(min_jacobian(shapes, displacement), f_centre.determinant());
  Eigen::Matrix3d rotation, left_stretch;
  if (!(smallest > 0.0) || !polar_decomposition(f_centre, rotation, left_stretch)) return smallest;

  // local displacement d = R^T x - X, g = K0 d, f = R g (per node)
  hex20::ElementVector local;
  for (int a = 0; a < hex20::num_nodes; ++a) {
    const Eigen::Vector3d x = element.reference_coords.row(a).transpose() + displacement.row(a).transpose();
    local.segment<3>(3 * a).noalias() = rotation.transpose() * x - element.reference_coords.row(a).transpose();
  }
  const hex20::ElementVector local_force = element.stiffness * local;
  for (int a = 0; a < hex20::num_nodes; ++a)
    force.segment<3>(3 * a).noalias() = rotation * local_force.segment<3>(3 * a);
  if (!tangent) return smallest;

  // A = R K0 R^T blockwise
  hex20::ElementMatrix& k = *tangent;
  for (int a = 0; a < hex20::num_nodes; ++a)
    for (int c = 0; c < hex20::num_nodes; ++c)
      k.block<3, 3>(3 * a, 3 * c).noalias() =
          rotation * element.stiffness.block<3, 3>(3 * a, 3 * c) * rotation.transpose();

  // P = A [x]_x - [R g]_x (60 x 3)
  NodeStack positions_cross, force_cross;
  for (int a = 0; a < hex20::num_nodes; ++a) {
    const Eigen::Vector3d x = element.reference_coords.row(a).transpose() + displacement.row(a).transpose();
    positions_cross.block<3, 3>(3 * a, 0) = cross_matrix(x);
    force_cross.block<3, 3>(3 * a, 0) = cross_matrix(force.segment<3>(3 * a));
  }
  NodeStack p = -force_cross;
  p.noalias() += k * positions_cross;

  // spin: (tr V I - V) omega = axial(dF R^T - R dF^T) = sum_a [R dN_a/dX]_x dx_a
  const Eigen::Matrix3d spin_inverse =
      (left_stretch.trace() * Eigen::Matrix3d::Identity() - left_stretch).inverse();
  Eigen::Matrix<double, 3, hex20::num_dofs> spin;
  for (int a = 0; a < hex20::num_nodes; ++a) {
    const Eigen::Vector3d h = rotation * element.centre_gradients.row(a).transpose();
    spin.block<3, 3>(0, 3 * a).noalias() = spin_inverse * cross_matrix(h);
  }
  k.noalias() += p * spin;
  return smallest;
}

}  // namespace myofem::fem
