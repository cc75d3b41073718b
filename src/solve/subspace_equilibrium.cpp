#include "solve/subspace_equilibrium.hpp"

#include <optional>

#include "solve/continuation_equilibrium.hpp"
#include "solve/projected_system.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

Eigen::VectorXd galerkin_equilibrium(const SecondOrderSystem& system, const LinearForceSplit* split, double time,
                                     const ReducedBasis& basis, const Eigen::VectorXd& initial,
                                     const NewtonOptions& newton, SplitProjections* projections) {
  const ProjectedSystem reduced(system, basis.vectors(), split, projections, &basis.set.mass_vectors);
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
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  SubspaceEquilibrium result;
  result.displacement = initial;
  Eigen::VectorXd residual(n);
  for (int k = 0;; ++k) {
    result.displacement = galerkin_equilibrium(system, split, time, basis, result.displacement, options.newton, projections);
    system.force(time, result.displacement, zero, residual);
    // the full model's Newton step from there
    Eigen::VectorXd step;
    try {
      const LinearisedStiffness tangent(system, time, result.displacement, zero, fallback);
      step = tangent.static_response(residual);
    } catch (const SolverError&) {
      if (!fallback) throw;
      step = fallback->static_response(residual);
    }
    const double scale = std::max(result.displacement.lpNorm<Eigen::Infinity>(), 1e-300);
    if (step.lpNorm<Eigen::Infinity>() <= options.tolerance * scale) {
      result.converged = true;
      return result;
    }
    if (k == options.max_iterations) return result;
    if (add_corrections(system.mass(), step, basis) == 0) {
      // the step lies in the span already: the Galerkin equilibrium is as good as the basis gets
      return result;
    }
    ++result.iterations;
  }
}

}  // namespace myofem::solve
