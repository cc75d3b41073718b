#include "model/reduced_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "model/muscle_reduction.hpp"
#include "model/slack_tendon_tangent.hpp"
#include "model/training_basis.hpp"
#include "solve/modal_derivatives.hpp"
#include "solve/subspace_equilibrium.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::model {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

solve::SubspaceEquilibriumOptions equilibrium_options(const ReductionProblem& problem) {
  solve::SubspaceEquilibriumOptions options;
  options.newton.force_scale = problem.force_scale();
  return options;
}

Eigen::MatrixXd static_responses(const solve::LinearisedStiffness& stiffness, const Eigen::MatrixXd& loads) {
  Eigen::MatrixXd out(loads.rows(), loads.cols());
  for (Eigen::Index j = 0; j < loads.cols(); ++j) out.col(j) = stiffness.static_response(loads.col(j));
  return out;
}

}  // namespace

Eigen::VectorXd reduced_equilibrium(const solve::SecondOrderSystem& system, const solve::LinearForceSplit* split,
                                    const solve::ReducedBasis& basis, const Eigen::VectorXd& initial,
                                    double force_scale) {
  solve::NewtonOptions newton;
  newton.force_scale = force_scale;
  return solve::galerkin_equilibrium(system, split, 0.0, basis, initial, newton);
}

ReducedModel::ReducedModel(const Model& model, const solve::SecondOrderSystem& full,
                           const solve::LinearForceSplit* split) {
  if (model.basis_cache && read_kept(model, *model.basis_cache, full, split)) return;
  build(MuscleReduction(model), full, split);
  if (model.basis_cache) keep(*model.basis_cache);
}

ReducedModel::ReducedModel(const ReductionProblem& problem, const solve::SecondOrderSystem& full,
                           const solve::LinearForceSplit* split) {
  build(problem, full, split);
}

void ReducedModel::build(const ReductionProblem& problem, const solve::SecondOrderSystem& full,
                         const solve::LinearForceSplit* split) {
  MYOFEM_PROFILE_SCOPE("reduction.build");
  const Clock::time_point start = Clock::now();
  const scene::ReductionSettings& settings = problem.settings();
  const int n = full.size();
  if (settings.modes >= n)
    throw InputError(settings.file, settings.line,
                     "[reduction] modes = " + std::to_string(settings.modes) + ": the model has only " +
                         std::to_string(n) + " free DOFs");

  if (settings.cubature_tolerance && !problem.single_muscle())
    throw InputError(settings.file, settings.line,
                     "[reduction] cubature_tolerance: not in a scene of several muscles ([[muscles]])");
  if (settings.cubature_tolerance && !dynamic_cast<const MuscleSystem*>(split))
    throw InputError(settings.file, settings.line,
                     "[reduction] cubature_tolerance: not with a dynamic [joint] (its coupled system is projected whole)");
  if (split) m_projections = std::make_unique<solve::SplitProjections>(*split);
  Clock::time_point at = Clock::now();
  solve::ReducedBasis path;  // the shapes the way from rest to the equilibrium went through
  const Eigen::VectorXd rest_state = linearisation_point(problem, full, split, path);
  m_summary.equilibrium_seconds = seconds_since(at);

  // the lowest modes there that the loads excite
  at = Clock::now();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  // the equilibrium's last tangent, else factorised here
  std::unique_ptr<solve::LinearisedStiffness> tangent = std::move(m_at_equilibrium);
  if (!tangent) tangent = std::make_unique<solve::LinearisedStiffness>(full, 0.0, rest_state, zero, m_at_rest.get());
  const solve::LinearisedStiffness& stiffness = *tangent;
  const Eigen::MatrixXd applied = problem.correction_loads(rest_state);
  solve::BasisParts parts;
  parts.modes = excited_modes(stiffness, settings, applied, n);
  m_summary.eigen_seconds = seconds_since(at);

  // static corrections: the equilibrium itself, K^-1 f of each load, the path there
  at = Clock::now();
  if (settings.corrections) {
    MYOFEM_PROFILE_SCOPE("reduction.corrections");
    const Eigen::MatrixXd responses = static_responses(stiffness, applied);
    // by blocks, not Eigen's comma initializer: an empty path is 0 x 0, which
    // that initializer takes for a new row of blocks
    parts.corrections.resize(n, 1 + responses.cols() + path.size());
    parts.corrections.col(0) = rest_state;
    parts.corrections.middleCols(1, responses.cols()) = responses;
    if (path.size() > 0) parts.corrections.rightCols(path.size()) = path.vectors();
  }
  m_basis = solve::make_reduced_basis(full.mass(), parts);
  if (settings.corrections && problem.has_fibers()) refine_at_full_activation(problem, stiffness, rest_state);
  m_summary.corrections_seconds = seconds_since(at);

  // modal derivatives of the lowest modes (the large-rotation part of the motion)
  if (settings.modal_derivatives > 0) {
    at = Clock::now();
    const int count = std::min<int>(settings.modal_derivatives, static_cast<int>(parts.modes.shapes.cols()));
    const double size = problem.extent();
    const Eigen::MatrixXd derivatives =
        solve::modal_derivatives(full, stiffness, 0.0, rest_state, zero, parts.modes.shapes, count, 1e-4 * size, split);
    const int kept = static_cast<int>(solve::m_orthonormal_append(full.mass(), derivatives, 1e-8, m_basis.set).size());
    m_basis.num_derivatives = kept;
    m_basis.num_dropped += static_cast<int>(derivatives.cols()) - kept;
    m_summary.derivatives_seconds = seconds_since(at);
  }

  // the POD of a short run of the full model: the shapes the one-sided passive force makes
  if (settings.training_duration) {
    const TrainingSummary training = append_training_basis(problem, full, training_settings(settings), m_basis);
    m_summary.num_training = training.vectors;
    m_summary.training_steps = training.steps;
    m_summary.training_seconds = training.seconds;
  }

  m_system = std::make_unique<solve::ProjectedSystem>(full, m_basis.vectors(), split, m_projections.get(),
                                                      &m_basis.set.mass_vectors);
  m_projections.reset();
  if (settings.damp_fast_modes) {
    // the reduced model's own modes above the cutoff follow quasi-statically: a frame cannot show them ring
    const Eigen::VectorXd coordinates = m_basis.coordinates_of(rest_state);
    m_system->set_added_damping(solve::critical_damping_above(*m_system, 0.0, coordinates,
                                                              Eigen::VectorXd::Zero(coordinates.size()),
                                                              2.0 * M_PI * *settings.cutoff_hz,
                                                              &m_summary.num_damped_modes));
  }
  if (settings.cubature_tolerance) {
    // the reduced forces of the fibers, tendons and nonlinear elasticity by a few elements' (the split's remainder)
    const auto* muscle = dynamic_cast<const MuscleSystem*>(split);
    m_cubature = build_muscle_cubature(*problem.single_muscle(), *muscle, m_basis, rest_state, m_active_equilibrium,
                                       *settings.cubature_tolerance);
    m_system->set_cubature(m_cubature->cubature.get());
    m_summary.cubature = true;
    m_summary.cubature_candidates = m_cubature->fit.num_candidates;
    m_summary.cubature_kept = m_cubature->fit.num_kept;
    m_summary.cubature_exact = m_cubature->fit.num_exact;
    m_summary.cubature_rows = m_cubature->cubature->num_rows();
    m_summary.cubature_samples = m_cubature->fit.num_samples;
    m_summary.cubature_error = m_cubature->fit.relative_error;
    m_summary.cubature_seconds = m_cubature->seconds;
    profile::add_count("reduction.cubature_elements", m_summary.cubature_kept + m_summary.cubature_exact);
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

ReducedModel::~ReducedModel() = default;

Eigen::VectorXd ReducedModel::linearisation_point(const ReductionProblem& problem, const solve::SecondOrderSystem& full,
                                                  const solve::LinearForceSplit* split, solve::ReducedBasis& path) {
  MYOFEM_PROFILE_SCOPE("reduction.equilibrium");
  const int n = full.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  // Newton in the span of the loads' responses at rest, growing it by its steps
  try {
    m_at_rest = std::make_unique<solve::LinearisedStiffness>(full, 0.0, zero, zero);
    const solve::LinearisedStiffness& at_rest = *m_at_rest;
    solve::BasisParts parts;
    parts.corrections = static_responses(at_rest, problem.correction_loads(zero));
    path = solve::make_reduced_basis(full.mass(), parts);
    if (path.size() == 0) {
      m_summary.linearised_about = "the rest state (no loads)";
      return zero;
    }
    // the Newton steps' tangent keeps slack tendons stiff (the equilibrium is the same)
    const SlackTendonTangent* steps = nullptr;
    solve::SubspaceEquilibriumOptions options = equilibrium_options(problem);
    if (const auto* muscle = dynamic_cast<const MuscleSystem*>(&full)) {
      auto floored = std::make_unique<const SlackTendonTangent>(*muscle);
      options.step_tangents = steps = floored.get();
      m_step_tangents = std::move(floored);
    }
    solve::SubspaceEquilibrium found =
        solve::subspace_equilibrium(full, split, 0.0, path, zero, &at_rest, options, m_projections.get());
    if (found.converged) {
      // the tangent at the last Newton iterate, where it is the equilibrium's to working accuracy
      // (and exact: no tendon was below the floor there)
      if (found.tangent && found.tangent_offset <= 1e-8 && (!steps || steps->num_floored(0.0, found.tangent_state) == 0))
        m_at_equilibrium = std::move(found.tangent);
      m_summary.linearised_about = "the static equilibrium at t = 0";
      m_summary.equilibrium_iterations = found.iterations;
      return found.displacement;
    }
  } catch (const SolverError&) {
  }
  // the static solver's load stepping and continuation
  path = solve::ReducedBasis{};
  try {
    const Eigen::VectorXd state = problem.static_equilibrium();
    m_summary.linearised_about = "the static equilibrium at t = 0 (by the static solver)";
    return state;
  } catch (const SolverError& e) {
    // a body nothing holds (free, under gravity): its modes about rest still span its motion
    m_summary.linearised_about = std::string("the rest state (no static equilibrium: ") + e.what() + ")";
    return zero;
  }
}

solve::Modes ReducedModel::excited_modes(const solve::LinearisedStiffness& stiffness, const scene::ReductionSettings& settings,
                                         const Eigen::MatrixXd& loads, int size) {
  // the lowest `wanted` excited modes: a pool twice as large (and a few), grown by the share of excited modes it held
  const auto lowest_excited = [&](int wanted) {
    for (int pool = std::min(size - 1, 2 * wanted + 8);;) {
      const solve::Modes candidates = stiffness.lowest_modes(pool);
      solve::Modes modes = solve::excited_modes(candidates, loads, wanted, 1e-8, &m_summary.num_skipped_modes);
      const int found = static_cast<int>(modes.eigenvalues.size());
      if (found >= wanted || pool == size - 1) return modes;
      const double share = std::max(found, 1) / static_cast<double>(pool);
      pool = std::min(size - 1, std::max(pool + 8, static_cast<int>(std::ceil(1.2 * wanted / share)) + 4));
    }
  };
  if (settings.modes > 0) return lowest_excited(settings.modes);
  const solve::Modes candidates = stiffness.modes_below(2.0 * M_PI * *settings.cutoff_hz, size - 1);
  solve::Modes modes = solve::excited_modes(candidates, loads, 0, 1e-8, &m_summary.num_skipped_modes);
  if (modes.eigenvalues.size() == 0) modes = lowest_excited(1);  // none below the cutoff: at least one
  return modes;
}

void ReducedModel::refine_at_full_activation(const ReductionProblem& problem, const solve::LinearisedStiffness& stiffness,
                                             const Eigen::VectorXd& rest_state) {
  MYOFEM_PROFILE_SCOPE("reduction.refinement");
  const ActiveSystem active = problem.at_full_activation();
  const solve::SecondOrderSystem& system = *active.system;
  const solve::LinearForceSplit* split = active.split;
  try {
    const solve::SubspaceEquilibrium found =
        solve::subspace_equilibrium(system, split, 0.0, m_basis, rest_state, &stiffness, equilibrium_options(problem),
                                    m_projections.get());
    m_summary.num_refinements = found.iterations;
    if (found.converged) m_active_equilibrium = found.displacement;
  } catch (const SolverError&) {
    // no reduced equilibrium at full activation: the corrections so far stay
  }
}

}  // namespace myofem::model
