#include "model/training_basis.hpp"

#include <chrono>
#include <string>

#include "model/muscle_reduction.hpp"
#include "solve/trajectory.hpp"
#include "solve/snapshot_pod.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::model {

TrainingSettings training_settings(const scene::ReductionSettings& settings) {
  TrainingSettings out;
  out.duration = settings.training_duration.value_or(0.0);
  out.rtol = settings.training_rtol.value_or(out.rtol);
  out.snapshots = settings.training_snapshots.value_or(out.snapshots);
  out.tolerance = settings.training_tolerance.value_or(out.tolerance);
  return out;
}

Eigen::MatrixXd training_snapshots(const Model& model, const solve::SecondOrderSystem& full,
                                   const TrainingSettings& settings, long* steps) {
  return training_snapshots(MuscleReduction(model), full, settings, steps);
}

Eigen::MatrixXd training_snapshots(const ReductionProblem& problem, const solve::SecondOrderSystem& full,
                                   const TrainingSettings& settings, long* steps) {
  MYOFEM_PROFILE_SCOPE("reduction.training_run");
  const double size = problem.extent();
  solve::IntegratorOptions options;
  options.rtol = settings.rtol;
  options.atol = settings.rtol * 1e-2 * size;
  const double interval = settings.duration / settings.snapshots;
  Eigen::MatrixXd snapshots(full.size(), settings.snapshots);
  int count = 0;
  const solve::OutputCallback keep = [&](double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd&) {
    if (time > 0.0 && count < settings.snapshots) snapshots.col(count++) = displacement;
  };
  // the same kinks the clip restarts at (the activation's, the anchors' motion)
  const std::vector<double> kinks = problem.loading_kinks(settings.duration);
  try {
    const solve::IntegratorStats stats =
        solve::integrate_trajectory(full, kinks, options, settings.duration, interval, keep);
    if (steps) *steps = stats.steps;
  } catch (const SolverError& e) {
    // the clip has not begun: the failure is the basis build's, not the clip's at that time
    throw SolverError(std::string("the training run of the full model ([reduction] training_duration) failed: ") +
                      e.what());
  }
  return snapshots.leftCols(count);
}

TrainingSummary append_training_basis(const ReductionProblem& problem, const solve::SecondOrderSystem& full,
                                      const TrainingSettings& settings, solve::ReducedBasis& basis) {
  const auto start = std::chrono::steady_clock::now();
  TrainingSummary summary;
  const Eigen::MatrixXd snapshots = training_snapshots(problem, full, settings, &summary.steps);
  summary.snapshots = static_cast<int>(snapshots.cols());
  const Eigen::MatrixXd pod = solve::residual_pod(full.mass(), basis.set, snapshots, settings.tolerance);
  summary.vectors = static_cast<int>(solve::m_orthonormal_append(full.mass(), pod, 1e-8, basis.set).size());
  basis.num_dropped += static_cast<int>(pod.cols()) - summary.vectors;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace myofem::model
