#include "model/tension_length.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "solve/continuation_equilibrium.hpp"
#include "solve/newton_equilibrium.hpp"
#include "util/errors.hpp"
#include "util/number_format.hpp"
#include "util/progress.hpp"

namespace myofem::model {

namespace {

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p;
  return sum / static_cast<double>(std::max<std::size_t>(1, points.size()));
}

/// The system with the clamp shifted and a constant activation.
MuscleSystem configured(const MuscleSystem& base, int clamp_group, const Eigen::Vector3d& shift, double activation) {
  muscle::TendonSet tendons = base.tendons();
  tendons.groups()[clamp_group].extra_offset = shift;
  return MuscleSystem(base.body(), base.operators(), base.fibers(), tendons,
                      muscle::Activation(muscle::PiecewiseLinear::constant(activation)));
}

/// Newton from each guess in turn until one converges, then pseudo-transient
/// continuation from the first (a relaxed muscle on a finer mesh falls
/// under gravity until its tendons catch it: Newton cannot start there).
Eigen::VectorXd solve_from_any(const MuscleSystem& system, std::initializer_list<Eigen::VectorXd> guesses,
                               const solve::NewtonOptions& options) {
  for (const auto& guess : guesses) {
    try {
      return solve::solve_equilibrium(system, 0.0, guess, options).displacement;
    } catch (const SolverError&) {
    }
  }
  return solve::solve_equilibrium_by_continuation(system, 0.0, *guesses.begin(), options).displacement;
}

/// `solve` with the experiment's point named in its error.
template <typename Solve>
Eigen::VectorXd at_point(double length_norm, const char* state, Solve solve) {
  try {
    return solve();
  } catch (const SolverError& e) {
    throw SolverError("tension-length at length " + format_number(length_norm, 4) + " (" + state + "): " + e.what());
  }
}

}  // namespace

std::vector<double> tension_length_series(int num_lengths) {
  std::vector<double> lengths;
  for (int i = 0; i < num_lengths; ++i) lengths.push_back(0.5 + 1.1 * i / (num_lengths - 1));
  lengths.push_back(1.0);
  return lengths;
}

MuscleAxis muscle_axis(const MuscleSystem& system, int clamp_group) {
  const auto& groups = system.tendons().groups();
  const auto& nodes = system.body().mesh().nodes;
  std::vector<Eigen::Vector3d> clamp_anchors, other_anchors, clamp_nodes, other_nodes;
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (int i = 0; i < groups[g].size(); ++i) {
      const bool is_clamp = static_cast<int>(g) == clamp_group;
      (is_clamp ? clamp_anchors : other_anchors).push_back(groups[g].anchors[i]);
      (is_clamp ? clamp_nodes : other_nodes).push_back(nodes.row(groups[g].nodes[i]).transpose());
    }
  if (clamp_anchors.empty() || other_anchors.empty())
    throw SolverError("the experiment needs a clamp tendon group and at least one other group");
  const Eigen::Vector3d direction = (centroid(clamp_anchors) - centroid(other_anchors)).normalized();
  return {direction, (centroid(clamp_nodes) - centroid(other_nodes)).dot(direction)};
}

std::vector<TensionLengthPoint> run_tension_length(const MuscleSystem& system, int clamp_group,
                                                   std::vector<double> length_norms, double max_isometric_force) {
  if (!system.fibers()) throw SolverError("tension-length needs a [muscle]");
  const MuscleAxis axis = muscle_axis(system, clamp_group);
  std::sort(length_norms.begin(), length_norms.end());
  solve::NewtonOptions newton;
  newton.force_scale = max_isometric_force;
  newton.stall_tolerance = 1e-3;  // equilibrium to 0.1% of F0 where the tangent is singular

  // continuation outward from the rest length, each solve from its neighbour
  const auto first_long = std::lower_bound(length_norms.begin(), length_norms.end(), 1.0) - length_norms.begin();
  std::vector<int> order;
  for (auto i = first_long; i < static_cast<long>(length_norms.size()); ++i) order.push_back(static_cast<int>(i));
  for (auto i = first_long - 1; i >= 0; --i) order.push_back(static_cast<int>(i));

  // a uniform stretch along the axis, per unit of length_norm: guesses that
  // keep the fibers in series equally long (on the descending limb a guess
  // that stretches only the last segment converges to a non-uniform branch)
  const auto& nodes = system.body().mesh().nodes;
  Eigen::VectorXd along = (nodes * axis.direction).eval();
  along = (along.array() - along.minCoeff()) / (along.maxCoeff() - along.minCoeff());
  Eigen::VectorXd stretch_full = Eigen::VectorXd::Zero(3 * nodes.rows());
  for (int n = 0; n < nodes.rows(); ++n) stretch_full.segment<3>(3 * n) = along[n] * axis.rest_length * axis.direction;
  const Eigen::VectorXd unit_stretch = system.body().dofs().restrict(stretch_full);

  std::vector<TensionLengthPoint> points(length_norms.size());
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(system.size());
  Eigen::VectorXd passive_guess = rest, active_guess = rest;
  double previous_lambda = 1.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    if (static_cast<long>(k) == static_cast<long>(length_norms.size()) - first_long) {
      passive_guess = active_guess = rest;
      previous_lambda = 1.0;
    }
    const double lambda = length_norms[i];
    const Eigen::Vector3d shift = (lambda - 1.0) * axis.rest_length * axis.direction;
    passive_guess += (lambda - previous_lambda) * unit_stretch;
    const Eigen::VectorXd active_guess_unstretched = active_guess;
    const double previous_lambda_active = previous_lambda;
    previous_lambda = lambda;

    const MuscleSystem passive = configured(system, clamp_group, shift, 0.0);
    const Eigen::VectorXd u_passive =
        at_point(lambda, "passive", [&] { return solve_from_any(passive, {passive_guess, rest}, newton); });

    // fully active: from the neighbour's active state, else ramp up from passive
    const MuscleSystem active = configured(system, clamp_group, shift, 1.0);
    Eigen::VectorXd u_active;
    try {
      // substeps of at most 0.01 in length keep Newton on the uniform branch
      const double from = lambda - (lambda - previous_lambda_active);
      const int substeps = std::max(1, static_cast<int>(std::ceil(std::abs(lambda - from) / 0.01)));
      u_active = active_guess_unstretched;
      for (int s = 1; s <= substeps; ++s) {
        const double mid = from + (lambda - from) * s / substeps;
        u_active += (lambda - from) / substeps * unit_stretch;
        const Eigen::Vector3d mid_shift = (mid - 1.0) * axis.rest_length * axis.direction;
        u_active = solve::solve_equilibrium(configured(system, clamp_group, mid_shift, 1.0), 0.0, u_active, newton).displacement;
      }
    } catch (const SolverError&) {
      u_active = at_point(lambda, "active", [&] {
        Eigen::VectorXd u = u_passive;
        for (double a : {0.25, 0.5, 0.75, 1.0}) u = solve_from_any(configured(system, clamp_group, shift, a), {u}, newton);
        return u;
      });
    }

    TensionLengthPoint& p = points[i];
    p.length_norm = lambda;
    p.fiber_length_passive_norm = system.fibers()->mean_length_norm(passive.positions(u_passive));
    p.fiber_length_active_norm = system.fibers()->mean_length_norm(active.positions(u_active));
    p.passive_force = passive.muscle_force(clamp_group, 0.0, u_passive);
    p.total_force = active.muscle_force(clamp_group, 0.0, u_active);
    p.active_force = p.total_force - p.passive_force;
    passive_guess = u_passive;
    active_guess = u_active;
    progress::report(static_cast<double>(k + 1));
  }
  return points;
}

}  // namespace myofem::model
