#pragma once
/// @file model_modes.hpp
/// The modes `myofem modes` reports: the model `simulate` integrates,
/// linearised about its static equilibrium (at the scene's activation at
/// t = 0, or one asked for), about the state `simulate` reaches at a time,
/// or the elastic body alone at rest. A dynamic [joint]'s angle is one more
/// DOF; a kinematic joint only follows the muscle and is left out.

#include <optional>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "scene/scene.hpp"
#include "solve/linearised_modes.hpp"

namespace myofem::model {

/// Which modes, about which state.
struct ModesQuery {
  int count = 10;                    ///< lowest modes wanted, >= 1
  std::optional<double> activation;  ///< fibers' constant activation; default the scene's at t = 0
  bool damped = false;               ///< also the damped problem (eigenvalues, pairing)
  bool elastic_only = false;         ///< the elastic body alone, at rest: no fibers, tendons, contact, loads
  /// Linearise about the state `simulate` reaches at this time, s (its
  /// velocity and activation with it) instead of the static equilibrium.
  std::optional<double> time;
};

struct ModelModes {
  solve::LinearisedModes modes;
  int num_dofs = 0;         ///< of the linearised system (the muscle's free DOFs, the joint's angle)
  double activation = 0.0;  ///< the fibers', at the state linearised about
  /// What was linearised, in words, for the listing's header.
  std::string linearised;
  /// Why the rest state stands in for the static equilibrium (empty when it does not):
  /// a body nothing holds against its loads has none, yet its modes about rest mean something.
  std::string at_rest_because;
  /// The rigid motions nothing holds (free-free modes are legitimate): how
  /// many, in words, and how many of the lowest modes were set to frequency 0.
  int num_rigid = 0;
  std::string free_motions;
  int num_zero = 0;
  /// A scene of several muscles: for each mode, the muscle holding the
  /// largest share of its kinetic energy phi^T M phi (M block-diagonal: the
  /// muscles', a dynamic joint's inertia), and that share of the whole.
  /// Empty for one muscle.
  std::vector<std::string> mode_muscle;
  std::vector<double> mode_muscle_share;
};

/// Throws InputError (at the scene file) for a query the model cannot answer:
/// `count` not below the DOFs, the damped problem beyond
/// solve::max_dense_modal_dofs, an activation without fibers, activation and
/// time together, or either with `elastic_only`. SolverError from the solvers.
/// Throws InputError (at `file`) for a query a model of `num_dofs` DOFs
/// cannot answer (see model_modes).
void check_modes_query(const std::string& file, bool has_fibers, const ModesQuery& query, int num_dofs);

/// A scene of several muscles: model/muscles_modes.hpp.
ModelModes model_modes(const scene::Scene& scene, const Model& model, const ModesQuery& query);

}  // namespace myofem::model
