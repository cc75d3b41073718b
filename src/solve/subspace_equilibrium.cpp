#include "solve/subspace_equilibrium.hpp"

#include <optional>
#include <stdexcept>

#include "solve/continuation_equilibrium.hpp"
#include "solve/projected_system.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

Eigen::VectorXd galerkin_equilibrium(const SecondOrderSystem& system, const LinearForceSplit* split, double time,
                                     const ReducedBasis& basis, const Eigen::VectorXd& initial,
                                     const NewtonOptions& newton, SplitProjections* projections) {
  ProjectedSystem reduced(system, basis.vectors(), split, projections, &basis.set.mass_vectors);
  reduced.set_static_only(true);
  const Eigen::VectorXd start = basis.coordinates_of(initial);
  Eigen::VectorXd coordinates;
  try {
    coordinates = solve_equilibrium(reduced, time, start, newton).displacement;
  } catch (const SolverError&) {
    coordinates = solve_equilibrium_by_continuation(reduced, time, start, newton).displacement;
  }
  return reduced.expand(coordinates);
}

SubspaceEquilibrium subspace_equilibrium(const SecondOrderSystem& system, const LinearForceSplit* split, double time,
                                         ReducedBasis& basis, const Eigen::VectorXd& initial,
                                         const LinearisedStiffness* fallback,
                                         const SubspaceEquilibriumOptions& options, SplitProjections* projections) {
  MYOFEM_PROFILE_SCOPE("reduction.subspace_equilibrium");
  if (basis.size() == 0) throw std::invalid_argument("subspace_equilibrium: an empty basis");
  std::optional<SplitProjections> own;
  if (split && !(projections && projections->of(*split))) projections = &own.emplace(*split);
  const int n = system.size();
  const SecondOrderSystem& step_system = options.step_tangents ? *options.step_tangents : system;
  if (step_system.size() != n) throw std::invalid_argument("subspace_equilibrium: step_tangents of another size");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  SubspaceEquilibrium result;
  result.displacement = initial;
  Eigen::VectorXd residual(n), step, tangent_at;
  double last_step = 0.0;
  for (int k = 0;; ++k) {
    result.displacement = galerkin_equilibrium(system, split, time, basis, result.displacement, options.newton, projections);
    system.force(time, result.displacement, zero, residual);
    const double scale = std::max(result.displacement.lpNorm<Eigen::Infinity>(), 1e-300);
    // converged: the step is negligible, or it no longer shrinks at the
    // Galerkin solves' own accuracy (the floor of their residuals)
    auto converged = [&](double size) {
      return size <= options.tolerance * scale || (size <= options.stall_tolerance * scale && size > 0.5 * last_step);
    };
    // where the last step was already small, the last tangent measures the
    // step from here as well as this iterate's would: no factorisation to
    // find that the steps have ended
    if (result.tangent && last_step <= 1e-5 * scale &&
        converged(result.tangent->static_response(residual).lpNorm<Eigen::Infinity>())) {
      result.converged = true;
      result.tangent_offset = (result.displacement - tangent_at).lpNorm<Eigen::Infinity>() / scale;
      result.tangent_state = tangent_at;
      return result;
    }
    // the full model's Newton step from there (into the last tangent's matrices and factor)
    try {
      if (result.tangent)
        result.tangent->relinearise(time, result.displacement, zero);
      else
        result.tangent = std::make_unique<LinearisedStiffness>(step_system, time, result.displacement, zero, fallback);
      step = result.tangent->static_response(residual);
      tangent_at = result.displacement;
    } catch (const SolverError&) {
      result.tangent.reset();
      if (!fallback) throw;
      step = fallback->static_response(residual);
    }
    if (converged(step.lpNorm<Eigen::Infinity>())) {
      result.converged = true;
      if (result.tangent) result.tangent_state = tangent_at;
      return result;
    }
    last_step = step.lpNorm<Eigen::Infinity>();
    if (k == options.max_iterations) return result;
    if (add_corrections(system.mass(), step, basis) == 0) {
      // the step lies in the span already: the Galerkin equilibrium is as good as the basis gets
      return result;
    }
    ++result.iterations;
  }
}

}  // namespace myofem::solve
