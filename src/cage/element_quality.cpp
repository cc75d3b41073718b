#include "cage/element_quality.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <limits>

#include "fem/quadrature.hpp"

namespace myofem::cage {

namespace {

double scaled(const Eigen::Matrix3d& jacobian) {
  const double lengths = jacobian.col(0).norm() * jacobian.col(1).norm() * jacobian.col(2).norm();
  return lengths > 0.0 ? jacobian.determinant() / lengths : -1.0;
}

Eigen::Matrix3d jacobian_at(const fem::hex20::NodeCoords& coords, const Eigen::Vector3d& xi) {
  fem::hex20::ShapeGradients gradients;
  fem::hex20::shape_gradients(xi, gradients);
  return coords.transpose() * gradients;  // J_ij = dx_i / dxi_j
}

}  // namespace

ElementQuality element_quality(const fem::hex20::NodeCoords& coords) {
  static const std::vector<fem::IntegrationPoint> rule = fem::gauss_hex(3);
  ElementQuality q;
  q.min_determinant = std::numeric_limits<double>::infinity();
  q.min_scaled_jacobian = std::numeric_limits<double>::infinity();
  for (const auto& point : rule) {
    const Eigen::Matrix3d j = jacobian_at(coords, point.xi);
    const double det = j.determinant();
    q.min_determinant = std::min(q.min_determinant, det);
    q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, scaled(j));
    q.volume += det * point.weight;
  }
  for (int c = 0; c < fem::hex20::num_corners; ++c) {
    const auto& n = fem::hex20::natural_coords[c];
    q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, scaled(jacobian_at(coords, Eigen::Vector3d(n[0], n[1], n[2]))));
  }
  return q;
}

MeshQuality mesh_quality(const fem::Mesh& mesh) {
  MeshQuality out;
  out.min_determinant = std::numeric_limits<double>::infinity();
  out.min_scaled_jacobian = std::numeric_limits<double>::infinity();
  for (int e = 0; e < mesh.num_elements(); ++e) {
    const ElementQuality q = element_quality(mesh.element_coords(e));
    out.min_determinant = std::min(out.min_determinant, q.min_determinant);
    if (q.min_scaled_jacobian < out.min_scaled_jacobian) {
      out.min_scaled_jacobian = q.min_scaled_jacobian;
      out.worst_element = e;
    }
    out.volume += q.volume;
  }
  return out;
}

}  // namespace myofem::cage
