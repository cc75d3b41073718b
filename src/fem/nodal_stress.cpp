#include "fem/nodal_stress.hpp"

#include <Eigen/LU>

#include <cmath>
#include <vector>

#include "fem/element_geometry.hpp"
#include "fem/hyperelastic.hpp"
#include "fem/linear_elastic.hpp"
#include "fem/nonlinear_element.hpp"

namespace myofem::fem {

namespace {

Eigen::Matrix3d hooke(const Eigen::Matrix3d& displacement_gradient, const Lame& lame) {
  const Eigen::Matrix3d strain = 0.5 * (displacement_gradient + displacement_gradient.transpose());
  return lame.lambda * strain.trace() * Eigen::Matrix3d::Identity() + 2.0 * lame.mu * strain;
}

/// sum_i values_i (x) dN_i/dX at xi: the gradient of the interpolated field.
Eigen::Matrix3d field_gradient(const hex20::NodeCoords& coords, const hex20::NodeCoords& values,
                               const Eigen::Vector3d& xi) {
  hex20::ShapeGradients natural;
  hex20::shape_gradients(xi, natural);
  const Eigen::Matrix3d jacobian = isoparametric_jacobian(coords, natural);
  const hex20::ShapeGradients spatial = natural * jacobian.inverse();  // dN/dX = dN/dxi J^{-1}
  return values.transpose() * spatial;
}

}  // namespace

double von_mises(const Eigen::Matrix3d& s) {
  const double normal = (s(0, 0) - s(1, 1)) * (s(0, 0) - s(1, 1)) + (s(1, 1) - s(2, 2)) * (s(1, 1) - s(2, 2)) +
                        (s(2, 2) - s(0, 0)) * (s(2, 2) - s(0, 0));
  const double shear = s(0, 1) * s(0, 1) + s(1, 2) * s(1, 2) + s(0, 2) * s(0, 2);
  return std::sqrt(0.5 * normal + 3.0 * shear);
}

Eigen::Matrix3d element_cauchy_stress(const hex20::NodeCoords& coords, const hex20::NodeCoords& displacement,
                                      const Eigen::Vector3d& xi, const MaterialConstants& material,
                                      const std::optional<NonlinearModel>& model) {
  const Lame lame = lame_parameters(material.youngs_modulus, material.poisson_ratio);
  const Eigen::Matrix3d gradient = field_gradient(coords, displacement, xi);
  if (!model) return hooke(gradient, lame);
  const Eigen::Matrix3d deformation = Eigen::Matrix3d::Identity() + gradient;
  if (*model == NonlinearModel::neo_hookean) {
    Eigen::Matrix3d second_piola;
    const double jacobian = deformation.determinant();
    if (!neo_hookean_stress(neo_hookean_from_youngs(material.youngs_modulus, material.poisson_ratio), deformation,
                            second_piola))
      return Eigen::Matrix3d::Zero();
    return deformation * second_piola * deformation.transpose() / jacobian;
  }
  // corotational: the element's rotation is that of F at its centre
  const Eigen::Matrix3d centre = Eigen::Matrix3d::Identity() + field_gradient(coords, displacement, Eigen::Vector3d::Zero());
  Eigen::Matrix3d rotation, left_stretch;
  if (!polar_decomposition(centre, rotation, left_stretch)) return Eigen::Matrix3d::Zero();
  const hex20::NodeCoords current = coords + displacement;
  const hex20::NodeCoords local = current * rotation - coords;  // rows: R^T x_i - X_i
  return rotation * hooke(field_gradient(coords, local, xi), lame) * rotation.transpose();
}

Eigen::VectorXd nodal_von_mises(const Mesh& mesh, const MaterialConstants& material,
                                const std::optional<NonlinearModel>& model, const Eigen::VectorXd& displacement) {
  std::vector<Eigen::Matrix3d> sum(mesh.num_nodes(), Eigen::Matrix3d::Zero());
  Eigen::VectorXi count = Eigen::VectorXi::Zero(mesh.num_nodes());
  for (int e = 0; e < mesh.num_elements(); ++e) {
    hex20::NodeCoords coords, element_displacement;
    for (int a = 0; a < hex20::num_nodes; ++a) {
      const int node = mesh.elements(e, a);
      coords.row(a) = mesh.nodes.row(node);
      element_displacement.row(a) = displacement.segment<3>(3 * node).transpose();
    }
    for (int a = 0; a < hex20::num_nodes; ++a) {
      const auto& natural = hex20::natural_coords[a];
      const Eigen::Vector3d xi(natural[0], natural[1], natural[2]);
      const int node = mesh.elements(e, a);
      sum[node] += element_cauchy_stress(coords, element_displacement, xi, material, model);
      ++count[node];
    }
  }
  Eigen::VectorXd equivalent = Eigen::VectorXd::Zero(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (count[n] > 0) equivalent[n] = von_mises(sum[n] / count[n]);
  return equivalent;
}

}  // namespace myofem::fem
