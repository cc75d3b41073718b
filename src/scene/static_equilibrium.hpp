#pragma once
/// @file static_equilibrium.hpp
/// The static equilibrium of a scene's model under its loads (gravity, nodal
/// loads), fibers at a constant activation, tendons and contact: what
/// `myofem static` reports and what `myofem modes` linearises about.

#include <Eigen/Core>

#include "scene/model.hpp"

namespace myofem::scene {

/// Whether the model is linear elastic with constant loads only (no fibers,
/// tendons, contact or large-deformation elasticity): one linear solve.
bool is_linear_elastic(const Model& model);

/// Free displacements at equilibrium, cm. Linear models: one sparse Cholesky
/// solve. Otherwise Newton, ramping the loads and the activation together
/// from zero; an increment that fails is halved (down to 1/1024), and then
/// pseudo-transient continuation goes to the full loads. Throws
/// SolverError when no equilibrium is found.
Eigen::VectorXd static_equilibrium(const Model& model, double activation);

}  // namespace myofem::scene
