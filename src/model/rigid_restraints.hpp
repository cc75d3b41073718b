#pragma once
/// @file rigid_restraints.hpp
/// What holds a model's body against its rigid-body motions, and which
/// motions nothing holds (solve/rigid_motions.hpp does the linear algebra):
///   - a [[fixed]] DOF holds its node along its axis;
///   - a tendon to a world anchor (or a dynamic [joint]'s tendon to the
///     body's insertion, which the hinge holds) holds its node in all three
///     directions: along itself by its stiffness, across by its tension
///     once taut;
///   - a collider holds each point that collides with it (nodes, embedded
///     surface vertices) along the surface's normal there, its rest
///     position's: the contact is frictionless, so sliding is not held.
/// The fibers' forces are internal (equal and opposite at two nodes): a
/// muscle held by nothing but its fibers is not held. A kinematic [joint]
/// only follows the muscle's end.

#include <string>
#include <vector>

#include "model/model.hpp"
#include "solve/rigid_motions.hpp"

namespace myofem::model {

/// The parts of the model's mesh with a free rigid motion.
/// @param[in] elastic_only the body alone: only its fixed DOFs hold it
/// @param[in] held_nodes nodes held in all three directions besides (a muscle's
///            tendons to a [joint] its model does not hold, in a scene of several)
std::vector<solve::FreeRigidMotions> free_rigid_motions(const Model& model, bool elastic_only = false,
                                                        const std::vector<int>& held_nodes = {});

/// "nothing holds the body against translation along x, y, z and rotation
/// about x, y, z" (one clause per free part); empty when free is.
std::string free_motions_phrase(const Model& model, const std::vector<solve::FreeRigidMotions>& free);

/// Free DOFs whose holding holds the model's free motions (see
/// solve::dofs_holding); empty when nothing is free.
std::vector<int> dofs_holding_free_motions(const Model& model);

/// The free DOFs' displacement less the model's free motions (see
/// solve::without_free_motions); unchanged when nothing is free.
Eigen::VectorXd without_free_motions(const Model& model, const Eigen::VectorXd& displacement);

/// Throws InputError on the scene (exit 2) when some rigid motion of the
/// model is free: a static equilibrium would be singular. Sliding on
/// frictionless contact is the exception when nothing else is free and the
/// loads (gravity, nodal loads) do not push the body along it: a body
/// resting on a floor under gravity normal to it has an equilibrium (not
/// unique: the solvers find the one that does not slide).
void require_held(const scene::Scene& scene, const Model& model);

}  // namespace myofem::model
