#include "scene/reduced_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "scene/correction_loads.hpp"
#include "scene/static_equilibrium.hpp"
#include "solve/continuation_equilibrium.hpp"
#include "solve/linearised_stiffness.hpp"
#include "solve/modal_derivatives.hpp"
#include "solve/newton_equilibrium.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::scene {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// The refinement stops once K^-1 r moves no DOF by more than this fraction
/// of the largest displacement: the reduced equilibrium is then the full one
/// to well below the 1e-8 a static comparison asks for.
constexpr double refinement_tolerance = 1e-10;
constexpr int max_refinements = 8;

double force_scale(const Model& model) {
  return std::max({1.0, model.max_isometric_force, model.operators->external_force.norm()});
}

/// A muscle-DOF vector padded with the joint's coordinate (zero) for a jointed system of size n + 1.
Eigen::MatrixXd padded(const Eigen::MatrixXd& muscle, int size) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(size, muscle.cols());
  out.topRows(muscle.rows()) = muscle;
  return out;
}

bool is_jointed(const Model& model) { return model.joint && model.joint->dynamic; }

}  // namespace

Eigen::VectorXd reduced_equilibrium(const solve::SecondOrderSystem& system, const solve::LinearForceSplit* split,
                                    const solve::ReducedBasis& basis, const Eigen::VectorXd& initial,
                                    double scale) {
  const solve::ProjectedSystem reduced(system, basis.vectors(), split);
  solve::NewtonOptions newton;
  newton.force_scale = scale;
  const Eigen::VectorXd start = basis.coordinates_of(initial);
  Eigen::VectorXd coordinates;
  try {
    coordinates = solve::solve_equilibrium(reduced, 0.0, start, newton).displacement;
  } catch (const SolverError&) {
    coordinates = solve::solve_equilibrium_by_continuation(reduced, 0.0, start, newton).displacement;
  }
  return reduced.expand(coordinates);
}

ReducedModel::ReducedModel(const Model& model, const solve::SecondOrderSystem& full,
                           const solve::LinearForceSplit* split) {
  MYOFEM_PROFILE_SCOPE("reduction.build");
  const Clock::time_point start = Clock::now();
  const ReductionSettings& settings = *model.reduction;
  const int n = full.size();
  const bool jointed = is_jointed(model);
  const double activation = model.activation ? (*model.activation)(0.0) : 0.0;

  // the linearisation point: the static equilibrium at t = 0 (rest when there is none)
  Eigen::VectorXd rest_state = Eigen::VectorXd::Zero(n);
  {
    MYOFEM_PROFILE_SCOPE("reduction.equilibrium");
    const Clock::time_point at = Clock::now();
    try {
      if (jointed) {
        const JointedEquilibrium equilibrium = jointed_static_equilibrium(model, activation);
        rest_state << equilibrium.displacement, equilibrium.angle - model.joint->initial_angle;
      } else {
        rest_state = static_equilibrium(model, activation);
      }
      m_summary.linearised_about = "the static equilibrium at t = 0";
    } catch (const SolverError& e) {
      // a body nothing holds (free, under gravity): its modes about rest still span its motion
      m_summary.linearised_about = std::string("the rest state (no static equilibrium: ") + e.what() + ")";
      rest_state.setZero();
    }
    m_summary.equilibrium_seconds = seconds_since(at);
  }

  // the loads the model answers to (they choose the modes and give the corrections)
  const int muscle_dofs = model.body->dofs().num_free();
  const CorrectionLoads loads = correction_loads(model, rest_state.head(muscle_dofs));
  Eigen::MatrixXd applied = jointed ? padded(loads.loads, n) : loads.loads;
  if (jointed) {
    applied.conservativeResize(n, applied.cols() + 1);
    applied.col(applied.cols() - 1) = Eigen::VectorXd::Unit(n, n - 1);  // a torque on the joint
  }

  // the lowest modes of the tangent there that the loads excite
  Clock::time_point at = Clock::now();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const solve::LinearisedStiffness stiffness(full, 0.0, rest_state, zero);
  solve::BasisParts parts;
  if (settings.modes > 0) {
    if (settings.modes >= n)
      throw InputError(settings.file, settings.line,
                       "[reduction] modes = " + std::to_string(settings.modes) + ": the model has only " +
                           std::to_string(n) + " free DOFs");
    // a pool twice as large, doubled while it holds too few excited modes
    for (int pool = std::min(n - 1, 2 * settings.modes);; pool = std::min(n - 1, 2 * pool)) {
      const solve::Modes candidates = stiffness.lowest_modes(pool);
      parts.modes = solve::excited_modes(candidates, applied, settings.modes, 1e-8, &m_summary.num_skipped_modes);
      if (parts.modes.eigenvalues.size() >= settings.modes || pool == n - 1) break;
    }
  } else {
    const solve::Modes candidates = stiffness.modes_below(2.0 * M_PI * *settings.cutoff_hz, n - 1);
    parts.modes = solve::excited_modes(candidates, applied, 0, 1e-8, &m_summary.num_skipped_modes);
    if (parts.modes.eigenvalues.size() == 0) parts.modes = stiffness.lowest_modes(1);  // at least one
  }
  m_summary.eigen_seconds = seconds_since(at);

  // static corrections: the equilibrium itself, then K^-1 f of each load
  at = Clock::now();
  if (settings.corrections) {
    MYOFEM_PROFILE_SCOPE("reduction.corrections");
    Eigen::MatrixXd corrections(n, applied.cols() + 1);
    int count = 0;
    if (rest_state.squaredNorm() > 0.0) corrections.col(count++) = rest_state;
    for (Eigen::Index j = 0; j < applied.cols(); ++j) corrections.col(count++) = stiffness.static_response(applied.col(j));
    parts.corrections = corrections.leftCols(count);
  }
  m_basis = solve::make_reduced_basis(full.mass(), parts);
  if (settings.corrections && model.fibers) refine_at_full_activation(model, stiffness, rest_state);
  m_summary.corrections_seconds = seconds_since(at);

  // modal derivatives of the lowest modes (the large-rotation part of the motion)
  if (settings.modal_derivatives > 0) {
    at = Clock::now();
    const int count = std::min<int>(settings.modal_derivatives, static_cast<int>(parts.modes.shapes.cols()));
    const auto& nodes = model.body->mesh().nodes;
    const double size = (nodes.colwise().maxCoeff() - nodes.colwise().minCoeff()).norm();
    parts.derivatives =
        solve::modal_derivatives(full, stiffness, 0.0, rest_state, zero, parts.modes.shapes, count, 1e-4 * size);
    const int kept = static_cast<int>(
        solve::m_orthonormal_append(full.mass(), parts.derivatives, 1e-8, m_basis.set).size());
    m_basis.num_derivatives = kept;
    m_basis.num_dropped += static_cast<int>(parts.derivatives.cols()) - kept;
    m_summary.derivatives_seconds = seconds_since(at);
  }

  m_system = std::make_unique<solve::ProjectedSystem>(full, m_basis.vectors(), split);
  if (settings.damp_fast_modes) {
    // the reduced model's own modes above the cutoff follow quasi-statically: a frame cannot show them ring
    const Eigen::VectorXd coordinates = m_basis.coordinates_of(rest_state);
    m_system->set_added_damping(solve::critical_damping_above(*m_system, 0.0, coordinates,
                                                              Eigen::VectorXd::Zero(coordinates.size()),
                                                              2.0 * M_PI * *settings.cutoff_hz,
                                                              &m_summary.num_damped_modes));
  }
  m_atol_scale = m_basis.vectors().cwiseAbs().colwise().maxCoeff().cwiseInverse().transpose();

  m_summary.size = m_basis.size();
  m_summary.num_modes = m_basis.num_modes;
  m_summary.num_corrections = m_basis.num_corrections;
  m_summary.num_derivatives = m_basis.num_derivatives;
  m_summary.num_dropped = m_basis.num_dropped;
  const Eigen::VectorXd& omega2 = m_basis.mode_omega2;
  m_summary.highest_mode_hz = omega2.size() > 0 ? std::sqrt(std::max(0.0, omega2[omega2.size() - 1])) / (2.0 * M_PI) : 0.0;
  m_summary.total_seconds = seconds_since(start);
  profile::add_count("reduction.basis_size", m_summary.size);
}

void ReducedModel::refine_at_full_activation(const Model& model, const solve::LinearisedStiffness& stiffness,
                                             const Eigen::VectorXd& rest_state) {
  MYOFEM_PROFILE_SCOPE("reduction.refinement");
  const solve::MuscleSystem active = model.system_with_activation(1.0);
  std::optional<solve::JointedMuscleSystem> jointed;
  if (is_jointed(model)) jointed.emplace(model.jointed(model.system_with_activation(1.0)));
  const solve::SecondOrderSystem& system = jointed ? static_cast<const solve::SecondOrderSystem&>(*jointed) : active;
  const solve::LinearForceSplit* split = jointed ? nullptr : &active;
  const double scale = force_scale(model);
  Eigen::VectorXd guess = rest_state, residual(system.size());
  for (int k = 0; k < max_refinements; ++k) {
    Eigen::VectorXd equilibrium;
    try {
      equilibrium = reduced_equilibrium(system, split, m_basis, guess, scale);
    } catch (const SolverError&) {
      return;  // no reduced equilibrium at full activation: the corrections so far stay
    }
    system.force(0.0, equilibrium, Eigen::VectorXd::Zero(system.size()), residual);
    // a Newton step from the reduced equilibrium (the tangent there: quadratic
    // convergence), or the tangent at t = 0's where that one is not definite
    Eigen::VectorXd correction;
    try {
      const solve::LinearisedStiffness tangent(system, 0.0, equilibrium, Eigen::VectorXd::Zero(system.size()));
      correction = tangent.static_response(residual);
    } catch (const SolverError&) {
      correction = stiffness.static_response(residual);
    }
    if (correction.lpNorm<Eigen::Infinity>() <= refinement_tolerance * equilibrium.lpNorm<Eigen::Infinity>()) return;
    if (solve::add_corrections(system.mass(), correction, m_basis) == 0) return;
    ++m_summary.num_refinements;
    guess = equilibrium;
  }
}

}  // namespace myofem::scene
