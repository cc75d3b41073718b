#pragma once
/// @file element_geometry.hpp
/// The isoparametric map of one 20-node element: Jacobian, spatial shape
/// gradients and volume weights at integration points, and the validity check
/// that rejects degenerate or inverted elements.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "fem/hex20.hpp"
#include "fem/quadrature.hpp"

namespace myofem::fem {

/// Jacobian of the isoparametric map, J_ij = dx_i / dxi_j.
/// @param[in] coords 20 x 3 nodal coordinates, cm
/// @param[in] gradients 20 x 3 natural shape gradients at the point
Eigen::Matrix3d isoparametric_jacobian(const hex20::NodeCoords& coords,
                                       const hex20::ShapeGradients& gradients);

/// Shape data of one element at one integration point in the reference
/// configuration.
struct PointShape {
  hex20::ShapeValues values;             ///< N_i
  hex20::ShapeGradients spatial_gradients;  ///< dN_i/dX_j, 1/cm
  double volume_weight;                  ///< det(J) * w, cm^3
};

/// Shape data at every point of `rule` for the element with nodes `coords`.
/// Assumes the element has been checked (see find_invalid_jacobian).
std::vector<PointShape> reference_shapes(const hex20::NodeCoords& coords,
                                         const std::vector<IntegrationPoint>& rule);

/// Where an element's Jacobian fails: the natural point and det(J).
struct InvalidJacobian {
  Eigen::Vector3d xi;
  double determinant;
};

/// Checks det(J) at the integration points of `rule` and at the 8 corners.
/// An element is degenerate when det(J) <= 1e-10 times the cube of its
/// bounding-box diagonal (scale-free, so the same mesh in mm or m passes).
/// @return the first failing point, or nothing when the element is valid.
std::optional<InvalidJacobian> find_invalid_jacobian(const hex20::NodeCoords& coords,
                                                     const std::vector<IntegrationPoint>& rule);

/// "(xi, eta, zeta)" with three decimals, for messages.
std::string format_natural_point(const Eigen::Vector3d& xi);

}  // namespace myofem::fem
