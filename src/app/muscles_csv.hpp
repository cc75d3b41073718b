#pragma once
/// @file muscles_csv.hpp
/// `simulate --csv/--displacements` for a scene of several muscles: per
/// output a row of time_s, force_dyn_<name> for each muscle with a measured
/// tendon group (or, without one, tendons to the joint: their summed tension), activation_<name> for each with fibers, elbow_angle_deg with
/// a joint, the mean displacement of --nset, and muscle_penetration_cm (the
/// deepest point of any muscle inside another, with [muscle_contact] or
/// without: MusclesDynamics::penetration);
/// --displacements columns ux_<muscle>_<id>.

#include <string>
#include <vector>

#include "model/dynamics.hpp"
#include "scene/scene.hpp"
#include "solve/cvode_integrator.hpp"

namespace myofem::app {

/// Integrates and writes what was asked (each file whole; on a SolverError
/// the rows simulated so far, then rethrows), with [reduction] the reduced
/// model's full states. Returns the integrator's figures.
/// @param[in] set_nodes --nset's nodes of the scene's mesh (empty: no columns)
/// @param[in] dynamics a scene of several muscles' (dynamics.muscles() not null)
solve::IntegratorStats write_muscles_csv(const scene::Scene& scene, const model::Dynamics& dynamics,
                                         const std::vector<int>& set_nodes, const std::string& csv_path,
                                         const std::string& displacements_path);

}  // namespace myofem::app
