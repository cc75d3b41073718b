#pragma once
/// @file muscle_cubature.hpp
/// [reduction] cubature_tolerance: the reduced model's fibers, tendons and
/// large-deformation elasticity by an element cubature (solve/reduced_cubature.hpp)
/// instead of the whole mesh at u = Phi q. The weights are fitted to the
/// reduced forces of the split's remainder at sample states of the reduced
/// model, each at activation 0 and 1 (the fibers' force is what the
/// activation changes; the scene's schedule lies between):
///   - the path of the sag: rest, half the equilibrium at t = 0, the
///     equilibrium, and on past it by a quarter; at half the sag and at the
///     sag also falling and rebounding at omega times the sag (omega the
///     lowest kept mode's: the fall from rest swings through the sag);
///   - the way on to the equilibrium at full activation (when the basis
///     build found it): half way, there, and a fifth past it;
///   - the step responses of the linearised model from rest to the sag
///     (relaxed) and from the sag on to the equilibrium at full activation
///     (active): each mode of the basis swinging as (1 - cos omega_i t), at
///     8 times over the lowest mode's period (the ringing the fall and the
///     pull set off);
///   - about each of the two equilibria, random combinations of the basis
///     vectors (a fixed seed) whose largest nodal displacement is a quarter
///     of the equilibrium's, at random rates whose largest nodal speed is
///     omega times the sag's: the ringing a clip shows.

#include <Eigen/Core>

#include <memory>
#include <optional>

#include "model/model.hpp"
#include "model/muscle_elements.hpp"
#include "solve/reduced_basis.hpp"
#include "solve/reduced_cubature.hpp"

namespace myofem::model {

struct MuscleCubature {
  std::unique_ptr<MuscleElements> elements;  ///< of the system the reduced model integrates
  std::unique_ptr<solve::ReducedCubature> cubature;
  solve::CubatureFit fit;
  double seconds = 0.0;  ///< the samples and the fit, wall
};

/// The sample states above, for `relaxed` and `active` (the system at
/// activation 0 and 1), in the coordinates of `basis`.
std::vector<solve::CubatureSample> cubature_samples(const solve::ReducedBasis& basis, const Eigen::VectorXd& equilibrium,
                                                    const std::optional<Eigen::VectorXd>& active_equilibrium,
                                                    const solve::ElementRemainder& relaxed,
                                                    const solve::ElementRemainder& active);

/// Fits the cubature of `system`'s remainder on `basis` to `tolerance`.
/// @throws InputError (the [reduction] table's line) for a system with contact
std::unique_ptr<MuscleCubature> build_muscle_cubature(const Model& model, const MuscleSystem& system,
                                                      const solve::ReducedBasis& basis,
                                                      const Eigen::VectorXd& equilibrium,
                                                      const std::optional<Eigen::VectorXd>& active_equilibrium,
                                                      double tolerance);

}  // namespace myofem::model
