#pragma once
/// @file quadrature.hpp
/// Tensor-product Gauss-Legendre rules on the reference cube [-1, 1]^3.

#include <Eigen/Core>

#include <vector>

namespace myofem::fem {

/// One integration point: natural coordinates and weight.
struct IntegrationPoint {
  Eigen::Vector3d xi;
  double weight;
};

/// Gauss-Legendre rule with `points_per_direction`^3 points (1 to 4 per
/// direction); 3 is C3D20's full rule and integrates its mass matrix exactly on
/// affine elements.
std::vector<IntegrationPoint> gauss_hex(int points_per_direction);

}  // namespace myofem::fem
