#pragma once
/// @file muscles_modes.hpp
/// `myofem modes` for a scene of several muscles: the whole MultiMuscleSystem
/// (every muscle's free DOFs, a dynamic [joint]'s angle after them)
/// linearised about its static equilibrium (model/muscles_equilibrium.hpp),
/// the state `simulate` reaches at --time, or, with --elastic, the muscles'
/// elastic bodies alone at rest (no fibers, tendons, contact, joint or
/// loads). Its matrices are block-diagonal plus the contact's and the
/// joint's coupling; the eigenproblem is solved as one muscle's is
/// (solve/linearised_modes.hpp). Each mode is assigned to the muscle holding
/// the largest share of its kinetic energy. Rigid motions nothing holds are
/// counted muscle by muscle, each by what holds it in its own model (its
/// [[fixed]], tendons and colliders, and its tendons to the joint's body);
/// the lowest that many modes within round-off of zero come out at 0 Hz.

#include "model/model_modes.hpp"

namespace myofem::model {

/// Requires model.has_muscles(); throws as model_modes.
ModelModes muscles_modes(const scene::Scene& scene, const Model& model, const ModesQuery& query);

}  // namespace myofem::model
