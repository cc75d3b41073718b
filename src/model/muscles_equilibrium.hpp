#pragma once
/// @file muscles_equilibrium.hpp
/// The static equilibrium of a scene of several muscles: each muscle under
/// its loads with its fibers at their t = 0 activation, pressing on the
/// others through [muscle_contact], and a dynamic [joint]'s body held by
/// their tendons. What `static` reports and `modes` linearises about.

#include <Eigen/Core>

#include <optional>

#include "model/model.hpp"

namespace myofem::model {

/// The state of MultiMuscleSystem (the muscles' free DOFs, cm, then the
/// joint coordinate q = theta - initial angle, rad, with a dynamic joint)
/// at equilibrium. Newton, ramping the loads and the activations together
/// from zero; an increment that fails is halved (down to 1/1024), and then
/// pseudo-transient continuation goes to the full loads. Throws SolverError
/// when no equilibrium is found.
/// @param[in] activation every muscle's fibers held at this, instead of their own at t = 0
Eigen::VectorXd muscles_static_equilibrium(const Model& model, std::optional<double> activation = std::nullopt);

}  // namespace myofem::model
