#include "embed/point_location.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "fem/element_geometry.hpp"

namespace myofem::embed {

namespace {

// Newton gives up once an iterate wanders this far from the cube
constexpr double max_natural_coordinate = 1e3;
// halvings of a step before the line search gives up
constexpr int max_step_halvings = 30;
// projected Gauss-Newton iterations at most
constexpr int max_projection_iterations = 60;

double element_diagonal(const fem::hex20::NodeCoords& coords) {
  return (coords.colwise().maxCoeff() - coords.colwise().minCoeff()).norm();
}

Eigen::Matrix3d natural_jacobian(const fem::hex20::NodeCoords& coords, const Eigen::Vector3d& xi) {
  fem::hex20::ShapeGradients gradients;
  fem::hex20::shape_gradients(xi, gradients);
  return fem::isoparametric_jacobian(coords, gradients);
}

Eigen::Vector3d clamp_to_cube(const Eigen::Vector3d& xi) {
  return xi.cwiseMax(-1.0).cwiseMin(1.0);
}

}  // namespace

bool in_reference_cube(const Eigen::Vector3d& xi, double slack) {
  return (xi.array().abs() <= 1.0 + slack).all();
}

Eigen::Vector3d map_to_element(const fem::hex20::NodeCoords& coords, const Eigen::Vector3d& xi) {
  fem::hex20::ShapeValues values;
  fem::hex20::shape_functions(xi, values);
  return coords.transpose() * values;
}

NaturalPoint invert_isoparametric_map(const fem::hex20::NodeCoords& coords,
                                      const Eigen::Vector3d& point, const Eigen::Vector3d& start,
                                      double relative_tolerance, int max_iterations) {
  const double tolerance = relative_tolerance * element_diagonal(coords);
  NaturalPoint out;
  out.xi = start;
  Eigen::Vector3d residual = map_to_element(coords, out.xi) - point;
  out.residual = residual.norm();

  for (; out.num_iterations < max_iterations && out.residual > tolerance; ++out.num_iterations) {
    // Newton step J dxi = -(x(xi) - point)
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(natural_jacobian(coords, out.xi));
    if (!(std::abs(lu.determinant()) > 0.0)) break;
    const Eigen::Vector3d step = -lu.solve(residual);
    if (!step.allFinite()) break;

    // backtrack until the residual drops
    double fraction = 1.0;
    bool decreased = false;
    for (int halving = 0; halving <= max_step_halvings; ++halving, fraction *= 0.5) {
      const Eigen::Vector3d trial = out.xi + fraction * step;
      const Eigen::Vector3d trial_residual = map_to_element(coords, trial) - point;
      if (trial_residual.norm() < out.residual) {
        out.xi = trial;
        residual = trial_residual;
        out.residual = trial_residual.norm();
        decreased = true;
        break;
      }
    }
    if (!decreased || out.xi.cwiseAbs().maxCoeff() > max_natural_coordinate) break;
  }
  out.converged = out.residual <= tolerance;
  return out;
}

ClosestPoint closest_point_in_element(const fem::hex20::NodeCoords& coords,
                                      const Eigen::Vector3d& point, const Eigen::Vector3d& start) {
  const double tiny_step = 1e-14;
  ClosestPoint out;
  out.xi = clamp_to_cube(start);
  Eigen::Vector3d residual = map_to_element(coords, out.xi) - point;
  double objective = residual.squaredNorm();

  for (int iteration = 0; iteration < max_projection_iterations && objective > 0.0; ++iteration) {
    const Eigen::Matrix3d jacobian = natural_jacobian(coords, out.xi);
    const Eigen::Vector3d gradient = jacobian.transpose() * residual;

    // coordinates held on a bound: at the bound with the gradient pushing outward
    bool any_free = false;
    std::array<bool, 3> held{};
    for (int k = 0; k < 3; ++k) {
      held[k] = (out.xi[k] <= -1.0 && gradient[k] > 0.0) || (out.xi[k] >= 1.0 && gradient[k] < 0.0);
      any_free = any_free || !held[k];
    }
    if (!any_free) break;

    // Gauss-Newton step on the free coordinates, (J^T J) d = -J^T r, with the
    // held rows and columns replaced by the identity (so d_k = 0 there)
    Eigen::Matrix3d normal = jacobian.transpose() * jacobian;
    Eigen::Vector3d rhs = -gradient;
    for (int k = 0; k < 3; ++k) {
      if (!held[k]) continue;
      normal.row(k).setZero();
      normal.col(k).setZero();
      normal(k, k) = 1.0;
      rhs[k] = 0.0;
    }
    const Eigen::Vector3d step = normal.fullPivLu().solve(rhs);
    if (!step.allFinite()) break;

    // projected backtracking
    double fraction = 1.0;
    bool decreased = false;
    Eigen::Vector3d moved = Eigen::Vector3d::Zero();
    for (int halving = 0; halving <= max_step_halvings; ++halving, fraction *= 0.5) {
      const Eigen::Vector3d trial = clamp_to_cube(out.xi + fraction * step);
      const Eigen::Vector3d trial_residual = map_to_element(coords, trial) - point;
      if (trial_residual.squaredNorm() < objective) {
        moved = trial - out.xi;
        out.xi = trial;
        residual = trial_residual;
        objective = trial_residual.squaredNorm();
        decreased = true;
        break;
      }
    }
    if (!decreased || moved.cwiseAbs().maxCoeff() < tiny_step) break;
  }
  out.distance = std::sqrt(objective);
  return out;
}

PointLocator::PointLocator(const fem::Mesh& mesh) {
  m_coords.reserve(static_cast<std::size_t>(mesh.num_elements()));
  std::vector<Eigen::AlignedBox3d> boxes;
  boxes.reserve(static_cast<std::size_t>(mesh.num_elements()));
  for (int e = 0; e < mesh.num_elements(); ++e) {
    m_coords.push_back(mesh.element_coords(e));
    boxes.push_back(element_bounds(m_coords.back()));
  }
  m_tree = ElementTree(std::move(boxes));
}

MeshLocation PointLocator::locate(const Eigen::Vector3d& point, double extrapolation_radius) const {
  MeshLocation out;

  // an element whose box holds the point and whose inverse map lands in the cube
  std::vector<int> candidates;
  m_tree.elements_containing(point, candidates);
  for (const int element : candidates) {
    const NaturalPoint natural = invert_isoparametric_map(m_coords[element], point);
    if (natural.converged && in_reference_cube(natural.xi)) {
      out.element = element;
      out.xi = natural.xi;
      out.inside = true;
      out.exact = true;
      return out;
    }
  }

  // otherwise the nearest element, by the distance to its closest point
  double distance = std::numeric_limits<double>::infinity();
  out.element = m_tree.nearest_element(
      point,
      [&](int element) { return closest_point_in_element(m_coords[element], point).distance; },
      distance);
  if (out.element < 0) return out;
  const ClosestPoint closest = closest_point_in_element(m_coords[out.element], point);
  out.xi = closest.xi;
  out.distance = closest.distance;
  if (!(closest.distance <= extrapolation_radius)) return out;

  // near enough: extrapolate, solving x(xi) = point from the closest point
  const NaturalPoint natural = invert_isoparametric_map(m_coords[out.element], point, closest.xi);
  if (!natural.converged) return out;
  out.xi = natural.xi;
  out.exact = true;
  out.inside = in_reference_cube(natural.xi);
  if (out.inside) out.distance = 0.0;
  return out;
}

}  // namespace myofem::embed
