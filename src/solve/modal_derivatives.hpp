#pragma once
/// @file modal_derivatives.hpp
/// Modal derivatives (Barbic & James 2005, "Real-time subspace integration
/// of St. Venant-Kirchhoff deformable models"): how the static response in
/// mode i changes as the body moves along mode j,
/// \f[ \Psi_{ij} = -K^{-1} \left( \frac{\partial K}{\partial q_j} \phi_i \right), \f]
/// with the tangent's directional derivative taken by central differences
/// of the system's own tangents. They span the quadratic (large-rotation)
/// part of the motion that linear modes miss; for a linear model they vanish.

#include <Eigen/Core>

#include "solve/linear_force_split.hpp"
#include "solve/linearised_stiffness.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::solve {

/// The derivatives of the first `count` columns of `modes`, pairs i <= j
/// (\f$ \Psi_{ij} = \Psi_{ji} \f$ for a potential force): count (count + 1) / 2
/// columns, in the order (0,0), (0,1), (1,1), (0,2), ...
/// @param[in] stiffness the factorised K at the state (u, v) at `time`
/// @param[in] modes n x >= count
/// @param[in] step cm: the central difference moves the nodes along mode j
///            by at most this much (a small fraction of the body's size)
/// @param[in] split if not null, a split of system's force: only its
///            remainder's tangents are differenced (the linear part's
///            derivative is zero), on their own few entries
Eigen::MatrixXd modal_derivatives(const SecondOrderSystem& system, const LinearisedStiffness& stiffness, double time,
                                  const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                  const Eigen::MatrixXd& modes, int count, double step,
                                  const LinearForceSplit* split = nullptr);

}  // namespace myofem::solve
