#include "fem/element_geometry.hpp"

#include <Eigen/LU>

#include "util/number_format.hpp"

namespace myofem::fem {

Eigen::Matrix3d isoparametric_jacobian(const hex20::NodeCoords& coords,
                                       const hex20::ShapeGradients& gradients) {
  return coords.transpose() * gradients;
}

std::vector<PointShape> reference_shapes(const hex20::NodeCoords& coords,
                                         const std::vector<IntegrationPoint>& rule) {
  std::vector<PointShape> out(rule.size());
  hex20::ShapeGradients natural;
  for (std::size_t q = 0; q < rule.size(); ++q) {
    hex20::shape_functions(rule[q].xi, out[q].values);
    hex20::shape_gradients(rule[q].xi, natural);
    const Eigen::Matrix3d jacobian = isoparametric_jacobian(coords, natural);
    // dN/dX = dN/dxi J^-1
    out[q].spatial_gradients = natural * jacobian.inverse();
    out[q].volume_weight = jacobian.determinant() * rule[q].weight;
  }
  return out;
}

std::optional<InvalidJacobian> find_invalid_jacobian(const hex20::NodeCoords& coords,
                                                     const std::vector<IntegrationPoint>& rule) {
  const double diagonal = (coords.colwise().maxCoeff() - coords.colwise().minCoeff()).norm();
  const double threshold = 1e-10 * diagonal * diagonal * diagonal;
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : rule) points.push_back(p.xi);
  for (int c = 0; c < hex20::num_corners; ++c) {
    const auto& n = hex20::natural_coords[c];
    points.emplace_back(n[0], n[1], n[2]);
  }
  hex20::ShapeGradients natural;
  for (const auto& xi : points) {
    hex20::shape_gradients(xi, natural);
    const double det = isoparametric_jacobian(coords, natural).determinant();
    if (!(det > threshold)) return InvalidJacobian{xi, det};
  }
  return std::nullopt;
}

std::string format_natural_point(const Eigen::Vector3d& xi) {
  return "(" + format_fixed(xi[0], 3) + ", " + format_fixed(xi[1], 3) + ", " + format_fixed(xi[2], 3) + ")";
}

}  // namespace myofem::fem
