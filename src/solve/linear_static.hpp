#pragma once
/// @file linear_static.hpp
/// Linear elastic equilibrium K u = f on the free DOFs, with prescribed
/// (possibly non-zero) displacements at the fixed DOFs.

#include <Eigen/Core>

#include "fem/elastic_body.hpp"

namespace myofem::solve {

/// Solves K_ff u_f = f_f - K_fc u_c by sparse Cholesky.
/// @param[in] body the discretised body (fixed DOFs define the split)
/// @param[in] external_force free-DOF load vector, dyne
/// @param[in] prescribed full-length displacement whose fixed entries are
///            imposed (free entries ignored), cm
/// @return full-length displacement, cm
Eigen::VectorXd solve_linear_static(const fem::ElasticBody& body, const Eigen::VectorXd& external_force,
                                    const Eigen::VectorXd& prescribed);

}  // namespace myofem::solve
