#pragma once
/// @file reduced_model.hpp
/// A scene's reduced dynamics ([reduction]): the Galerkin projection of its
/// equations of motion onto a small basis (solve::ProjectedSystem). The
/// basis: the lowest modes of the model linearised about its static
/// equilibrium at t = 0 (`myofem modes` finds the same ones) that some load
/// excites, then static corrections, M-orthonormalised:
///   - that equilibrium itself (the motion from rest ends there), and the
///     span the Newton steps from rest to it went through,
///   - K^-1 f for each of the model's correction loads (correction_loads.hpp),
///   - with fibers, the equilibrium at full activation by refinement: the
///     reduced equilibrium there is solved, and the full model's Newton step
///     from it (its residual through its tangent there) joins the basis, until
///     the reduced equilibrium is the full one (the nonlinear part of the
///     response that K^-1 f misses; Newton's quadratic convergence: 4 steps
///     on the frog),
///   - with a dynamic [joint], the response to a torque on the joint;
/// then, when asked, modal derivatives of the lowest modes, and the POD of a
/// short training run of the full model (model/training_basis.hpp).

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "model/muscle_cubature.hpp"
#include "model/reduction_problem.hpp"
#include "solve/linearised_stiffness.hpp"
#include "solve/projected_system.hpp"
#include "solve/reduced_basis.hpp"

namespace myofem::model {

/// How the basis was built, for --stats and --profile.
struct ReductionSummary {
  int size = 0;             ///< r
  int num_modes = 0;
  int num_skipped_modes = 0;  ///< lower modes no load excites (the scene's symmetry keeps them at rest)
  int num_corrections = 0;  ///< static corrections kept (the refinements included)
  int num_refinements = 0;  ///< of them, from the refinement at full activation
  int num_derivatives = 0;
  int num_dropped = 0;      ///< already in the span
  int num_training = 0;     ///< POD vectors of the training run ([reduction] training_duration)
  long training_steps = 0;  ///< its CVODE steps
  double training_seconds = 0.0;  ///< the run and its POD, wall
  int num_damped_modes = 0; ///< the reduced model's modes above the cutoff, damped critically
  double highest_mode_hz = 0.0;
  std::string linearised_about;  ///< "the static equilibrium at t = 0", or why the rest state instead
  int equilibrium_iterations = 0;  ///< full Newton steps the equilibrium took (in a growing span)
  // wall time, s
  double equilibrium_seconds = 0.0;
  double eigen_seconds = 0.0;        ///< the tangent's factorisation and the eigen-solve
  double corrections_seconds = 0.0;  ///< static responses and refinements
  double derivatives_seconds = 0.0;
  double total_seconds = 0.0;
  // [reduction] cubature_tolerance
  bool cubature = false;
  int cubature_candidates = 0;  ///< elements the fit chose among (fibers, bricks)
  int cubature_kept = 0;        ///< of them, kept with a weight
  int cubature_exact = 0;       ///< elements always evaluated (tendons)
  int cubature_rows = 0;        ///< the basis rows the kept elements read
  int cubature_samples = 0;
  double cubature_error = 0.0;  ///< the fit's relative error on its samples
  double cubature_seconds = 0.0;
  // [reduction] basis_cache (model/kept_basis.hpp)
  std::string read_from;      ///< the file the basis was read from instead of built; empty: built
  double read_seconds = 0.0;  ///< reading it and setting the reduced model up, wall
  std::string kept_in;        ///< the file the built basis was kept in; empty: none
};

class ReducedModel {
 public:
  /// Builds the basis of `full` (the muscle's system, or the muscle with a
  /// dynamic [joint]'s body) for model.reduction. With model.basis_cache it
  /// reads the basis kept there when its key matches instead, and keeps a
  /// basis it builds there (model/kept_basis.hpp); a file it cannot read or
  /// write is a one-line warning on stderr, not an error.
  /// @param[in] full the system to reduce (reference kept: it must outlive this)
  /// @param[in] split full's linear force split, or null (reference kept)
  /// Throws SolverError when the linearised model has no stable state to expand about.
  ReducedModel(const Model& model, const solve::SecondOrderSystem& full, const solve::LinearForceSplit* split);
  /// The same for any model that answers ReductionProblem (a scene of several
  /// muscles: MusclesReduction), always built (no kept basis); `problem` is
  /// needed only while building.
  ReducedModel(const ReductionProblem& problem, const solve::SecondOrderSystem& full,
               const solve::LinearForceSplit* split);
  ~ReducedModel();

  const solve::ProjectedSystem& system() const { return *m_system; }
  const solve::ReducedBasis& basis() const { return m_basis; }
  const ReductionSummary& summary() const { return m_summary; }
  /// Per coordinate: 1 / the largest nodal displacement of a unit of it, so
  /// that CVODE's atol (cm) means the same for every coordinate (IntegratorOptions::atol_scale).
  const Eigen::VectorXd& atol_scale() const { return m_atol_scale; }

 private:
  /// The basis build (the constructor without a kept basis).
  void build(const ReductionProblem& problem, const solve::SecondOrderSystem& full, const solve::LinearForceSplit* split);
  /// Sets this up from the basis kept at `file` (reduced_model_cache.cpp);
  /// false, with a warning naming the file and why, where it cannot be used.
  bool read_kept(const Model& model, const Model::BasisCacheFile& file, const solve::SecondOrderSystem& full,
                 const solve::LinearForceSplit* split);
  /// Keeps the basis just built at `file`; a warning where it cannot be written.
  void keep(const Model::BasisCacheFile& file);

  /// The static equilibrium at t = 0, by Newton steps from rest in a growing
  /// span (solve::subspace_equilibrium, started from the loads' static
  /// responses at rest; `path` returns that span), else by the static
  /// solver, else the rest state (a body nothing holds).
  Eigen::VectorXd linearisation_point(const ReductionProblem& problem, const solve::SecondOrderSystem& full,
                                      const solve::LinearForceSplit* split, solve::ReducedBasis& path);
  /// The lowest modes the loads excite: `modes` of them, or those below the cutoff.
  solve::Modes excited_modes(const solve::LinearisedStiffness& stiffness, const scene::ReductionSettings& settings,
                             const Eigen::MatrixXd& loads, int size);
  /// Solves the reduced equilibrium at full activation and adds the full
  /// model's Newton step from it to the basis, until that step is negligible
  /// (`stiffness`, the tangent at t = 0, where the one there is not definite).
  void refine_at_full_activation(const ReductionProblem& problem, const solve::LinearisedStiffness& stiffness,
                                 const Eigen::VectorXd& rest_state);

  std::unique_ptr<solve::LinearisedStiffness> m_at_rest;  // the tangent at rest, while building
  // the equilibrium's Newton steps' system (slack tendons stiff): m_at_equilibrium refers to it
  std::unique_ptr<const solve::SecondOrderSystem> m_step_tangents;
  std::unique_ptr<solve::LinearisedStiffness> m_at_equilibrium;  // the equilibrium's last, until the eigen-solve takes it
  std::unique_ptr<solve::SplitProjections> m_projections;  // the split's projection, grown with the basis
  solve::ReducedBasis m_basis;
  std::unique_ptr<solve::ProjectedSystem> m_system;
  std::optional<Eigen::VectorXd> m_active_equilibrium;  // the refinement's, when it converged
  std::unique_ptr<MuscleCubature> m_cubature;           // [reduction] cubature_tolerance
  ReductionSummary m_summary;
  Eigen::VectorXd m_atol_scale;
};

/// The reduced equilibrium of `system` (a muscle or jointed system) in the
/// span of `basis`: Newton in the coordinates from the projection of
/// `initial`, else pseudo-transient continuation; the full displacement.
/// Throws SolverError when none is found.
Eigen::VectorXd reduced_equilibrium(const solve::SecondOrderSystem& system, const solve::LinearForceSplit* split,
                                    const solve::ReducedBasis& basis, const Eigen::VectorXd& initial,
                                    double force_scale);

}  // namespace myofem::model
