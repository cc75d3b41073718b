#pragma once
/// @file point_location.hpp
/// Natural coordinates of a point in a 20-node element (Newton inversion of
/// the isoparametric map), the closest point of an element, and the search for
/// the element that holds a point in a whole mesh.

#include <Eigen/Core>

#include <vector>

#include "embed/element_tree.hpp"
#include "fem/hex20.hpp"
#include "fem/mesh.hpp"

namespace myofem::embed {

/// How far outside [-1, 1]^3 a natural point may be and still count as
/// inside: |xi_k| <= 1 + inside_slack.
inline constexpr double inside_slack = 1e-9;

/// Whether |xi_k| <= 1 + slack for k = 1, 2, 3.
bool in_reference_cube(const Eigen::Vector3d& xi, double slack = inside_slack);

/// The point of the element at natural coordinates xi,
/// \f$ x(\xi) = \sum_i N_i(\xi) x_i \f$.
/// @param[in] coords 20 x 3 nodal coordinates, cm
/// @param[in] xi natural coordinates (any, the map extrapolates)
/// @return x(xi), cm
Eigen::Vector3d map_to_element(const fem::hex20::NodeCoords& coords, const Eigen::Vector3d& xi);

/// The answer of invert_isoparametric_map.
struct NaturalPoint {
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();  ///< natural coordinates, not clamped
  bool converged = false;  ///< residual <= the requested tolerance
  double residual = 0.0;   ///< |x(xi) - point|, cm
  int num_iterations = 0;
};

/// Solves x(xi) = point for xi by Newton's method with a backtracking line
/// search on |x(xi) - point|. The default start, the element centre, makes the
/// first step the inverse of the element's affine part, so a brick converges in
/// one step; pass a better start when one is known. xi is not confined to the
/// cube, so points just outside the element get extrapolated coordinates.
/// @param[in] coords 20 x 3 nodal coordinates, cm
/// @param[in] point the point, cm
/// @param[in] start first iterate
/// @param[in] relative_tolerance converged when the residual is at most this
///   times the element's bounding-box diagonal
/// @param[in] max_iterations Newton steps at most
NaturalPoint invert_isoparametric_map(const fem::hex20::NodeCoords& coords,
                                      const Eigen::Vector3d& point,
                                      const Eigen::Vector3d& start = Eigen::Vector3d::Zero(),
                                      double relative_tolerance = 1e-12, int max_iterations = 50);

/// The answer of closest_point_in_element.
struct ClosestPoint {
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();  ///< natural coordinates in [-1, 1]^3
  double distance = 0.0;                         ///< |x(xi) - point|, cm
};

/// The point of the element nearest to `point`: minimises |x(xi) - point|^2
/// over xi in [-1, 1]^3 by projected Gauss-Newton (free coordinates take the
/// Gauss-Newton step, coordinates on a bound that the gradient pushes outward
/// stay there, and the step is projected back onto the cube). A local
/// minimiser; for a point inside the element, the point itself.
/// @param[in] coords 20 x 3 nodal coordinates, cm
/// @param[in] point the point, cm
/// @param[in] start first iterate (clamped to the cube)
ClosestPoint closest_point_in_element(const fem::hex20::NodeCoords& coords,
                                      const Eigen::Vector3d& point,
                                      const Eigen::Vector3d& start = Eigen::Vector3d::Zero());

/// Where a point lies in a mesh.
struct MeshLocation {
  int element = -1;  ///< the element holding the point, or the nearest one; -1: empty mesh
  /// Natural coordinates in `element`: inside the cube for a point inside;
  /// extrapolated (outside the cube) for a point outside within the
  /// extrapolation radius; else the nearest point's, clamped.
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();
  bool inside = false;    ///< xi is in the cube (within inside_slack) and x(xi) = point
  double distance = 0.0;  ///< 0 inside; else from the point to the nearest element, cm
  bool exact = false;     ///< x(xi) = point up to the Newton tolerance (inside or extrapolated)
};

/// Locates points in the reference configuration of a mesh: an AABB tree over
/// element bounds gives the candidate elements, Newton inversion decides.
/// Keeps its own copy of each element's coordinates (the mesh may go away).
class PointLocator {
 public:
  /// @param[in] mesh the mesh whose nodes and elements are searched
  explicit PointLocator(const fem::Mesh& mesh);

  int num_elements() const { return static_cast<int>(m_coords.size()); }
  const ElementTree& tree() const { return m_tree; }

  /// Finds the element that holds `point` (the lowest-numbered one when the
  /// point is on a shared face). When none does, finds the nearest element
  /// (closest_point_in_element over the elements whose box is near enough)
  /// and, if it is within `extrapolation_radius`, the unclamped natural
  /// coordinates of the point in it, so that x(xi) = point still holds.
  /// @param[in] point the point, cm
  /// @param[in] extrapolation_radius how far outside to extrapolate, cm
  MeshLocation locate(const Eigen::Vector3d& point, double extrapolation_radius) const;

 private:
  std::vector<fem::hex20::NodeCoords> m_coords;  ///< #elements element coordinates, cm
  ElementTree m_tree;
};

}  // namespace myofem::embed
