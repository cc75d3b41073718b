#include "solve/continuation_equilibrium.hpp"

#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>

#include "util/errors.hpp"
#include "util/number_format.hpp"
#include "util/profiler.hpp"
#include "util/progress.hpp"

namespace myofem::solve {

NewtonResult solve_equilibrium_by_continuation(const SecondOrderSystem& system, double time,
                                               const Eigen::VectorXd& initial, const NewtonOptions& options,
                                               int max_steps) {
  MYOFEM_PROFILE_SCOPE("statics.continuation");
  const int n = system.size();
  const Eigen::VectorXd zero_velocity = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd u = initial, residual(n), trial_residual(n);
  system.force(time, u, zero_velocity, residual);
  SparseMatrix stiffness = system.mass(), damping = system.mass();
  system.tangents(time, u, zero_velocity, stiffness, damping);
  const SparseMatrix& mass = system.mass();
  // start at the body's own frequency scale: the first steps are a damped fall
  const double mu_start = std::abs(stiffness.diagonal().sum()) / mass.diagonal().sum();
  double mu = mu_start;
  // hand over to Newton once the residual is this small
  const double handover = 1e-6 * options.force_scale;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
  bool analysed = false;
  for (int step = 0; step < max_steps; ++step) {
    progress::add_steps(1);
    if (residual.norm() <= handover) return solve_equilibrium(system, time, u, options);
    if (!std::isfinite(residual.norm())) break;
    SparseMatrix shifted = stiffness + mu * mass;
    shifted.makeCompressed();
    if (!analysed) lu.analyzePattern(shifted), analysed = true;
    lu.factorize(shifted);
    bool accepted = false;
    double ratio = 10.0;
    if (lu.info() == Eigen::Success) {
      const Eigen::VectorXd trial = u + lu.solve(residual);
      try {
        system.force(time, trial, zero_velocity, trial_residual);
        // any finite step is taken (a fall under gravity keeps |f| flat
        // until the tendons catch it); only a growing residual shrinks it
        ratio = trial_residual.norm() / residual.norm();
        accepted = std::isfinite(ratio) && ratio < 2.0;
      } catch (const SolverError&) {
        // an unphysical trial state (inverted element): a smaller step
      }
      if (accepted) {
        u = trial;
        residual = trial_residual;
        system.tangents(time, u, zero_velocity, stiffness, damping);
      }
    }
    // switched evolution relaxation: the pseudo time step follows the residual's
    // fall, and grows slowly while the residual stays flat
    mu *= accepted ? std::clamp(0.7 * ratio, 0.05, 10.0) : 10.0;
    if (mu > 1e12 * mu_start) break;
  }
  throw SolverError("continuation did not reach equilibrium in " + std::to_string(max_steps) + " steps (residual " +
                    format_number(residual.norm(), 3) + " dyne)");
}

}  // namespace myofem::solve
