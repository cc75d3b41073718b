#include "solve/newton_equilibrium.hpp"

#include <Eigen/SparseLU>

#include <cmath>

#include "util/errors.hpp"
#include "util/number_format.hpp"
#include "util/profiler.hpp"
#include "util/progress.hpp"

namespace myofem::solve {

NewtonResult solve_equilibrium(const SecondOrderSystem& system, double time, const Eigen::VectorXd& initial,
                               const NewtonOptions& options) {
  MYOFEM_PROFILE_SCOPE("statics.newton");
  const int n = system.size();
  const Eigen::VectorXd zero_velocity = Eigen::VectorXd::Zero(n);
  NewtonResult result;
  result.displacement = initial;
  Eigen::VectorXd residual(n), trial_residual(n);
  system.force(time, result.displacement, zero_velocity, residual);

  SparseMatrix stiffness = system.mass(), damping = system.mass();
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
  Eigen::Index analysed_entries = -1;  // the pattern analysed (it grows when contact reaches new pairs)
  const double force_floor = options.force_tolerance * options.force_scale;

  for (int it = 0; it < options.max_iterations; ++it) {
    result.iterations = it;
    result.residual_norm = residual.norm();
    if (!std::isfinite(result.residual_norm)) throw SolverError("Newton: the residual is not finite");
    if (result.residual_norm <= force_floor) return result;

    progress::add_steps(1);
    system.tangents(time, result.displacement, zero_velocity, stiffness, damping);
    stiffness.makeCompressed();
    if (stiffness.nonZeros() != analysed_entries) {
      lu.analyzePattern(stiffness);
      analysed_entries = stiffness.nonZeros();
    }
    lu.factorize(stiffness);
    if (lu.info() != Eigen::Success) throw SolverError("Newton: the tangent stiffness is singular");
    const Eigen::VectorXd step = lu.solve(residual);

    // backtracking: halve the step until the residual norm drops
    double alpha = 1.0;
    Eigen::VectorXd trial;
    bool descended = false;
    for (int k = 0; k < 30 && !descended; ++k) {
      if (k > 0) alpha *= 0.5;
      trial = result.displacement + alpha * step;
      try {
        system.force(time, trial, zero_velocity, trial_residual);
      } catch (const SolverError&) {
        continue;  // an unphysical trial state: shorten the step
      }
      descended = std::isfinite(trial_residual.norm()) && trial_residual.norm() < result.residual_norm;
    }
    if (!descended) {
      if (result.residual_norm <= options.stall_tolerance * options.force_scale) {
        result.stalled = true;
        return result;
      }
      break;
    }
    result.displacement = trial;
    residual = trial_residual;
    const double step_norm = alpha * step.cwiseAbs().maxCoeff();
    if (step_norm <= options.step_tolerance * (1.0 + result.displacement.cwiseAbs().maxCoeff())) {
      result.iterations = it + 1;
      result.residual_norm = residual.norm();
      return result;
    }
  }
  throw SolverError("Newton did not converge in " + std::to_string(options.max_iterations) + " iterations (residual " +
                    format_number(residual.norm(), 3) + " dyne)");
}

}  // namespace myofem::solve
