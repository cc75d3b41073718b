#pragma once
/// @file training_basis.hpp
/// [reduction] training_duration: a basis from the model's own motion. The
/// full model runs from rest over a short time at a coarse tolerance; the
/// part of its states that the basis (modes, corrections, derivatives)
/// misses is decomposed (POD, solve/snapshot_pod.hpp) and its leading
/// directions join the basis. Modes linearised about one state cannot follow
/// the fibers' one-sided passive force (zero below the rest length,
/// quadratic above: each segment switches as it crosses that knee); the
/// motion itself is low-rank, and its first milliseconds already hold the
/// shapes the switching makes.

#include <Eigen/Core>

#include "model/model.hpp"
#include "model/reduction_problem.hpp"
#include "solve/reduced_basis.hpp"

namespace myofem::model {

/// The settings' defaults, resolved.
struct TrainingSettings {
  double duration = 0.0;   ///< s
  double rtol = 1e-3;      ///< CVODE's; atol is rtol times 1e-2 of the body's size, cm
  int snapshots = 50;      ///< states, at duration / snapshots apart (t = 0, at rest, is not one)
  double tolerance = 1e-4; ///< POD: singular values relative to the snapshots' largest
};
TrainingSettings training_settings(const scene::ReductionSettings& settings);

/// The full model's states from rest, n x snapshots (cm), at duration k / snapshots, k = 1..snapshots.
/// @param[in] full the system the reduced model projects (a muscle, or one with a dynamic joint)
/// @param[out] steps if not null: CVODE's steps
/// Throws SolverError when the integration fails.
Eigen::MatrixXd training_snapshots(const ReductionProblem& problem, const solve::SecondOrderSystem& full,
                                   const TrainingSettings& settings, long* steps = nullptr);
/// The same for one muscle's model (MuscleReduction).
Eigen::MatrixXd training_snapshots(const Model& model, const solve::SecondOrderSystem& full,
                                   const TrainingSettings& settings, long* steps = nullptr);

/// What append_training_basis did, for --stats.
struct TrainingSummary {
  int snapshots = 0;
  int vectors = 0;   ///< POD vectors kept
  long steps = 0;    ///< the training run's CVODE steps
  double seconds = 0.0;  ///< the run and the POD, wall
};

/// Runs the training and appends the POD of its states' residual to `basis` (after its derivatives).
TrainingSummary append_training_basis(const ReductionProblem& problem, const solve::SecondOrderSystem& full,
                                      const TrainingSettings& settings, solve::ReducedBasis& basis);

}  // namespace myofem::model
