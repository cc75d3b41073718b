#pragma once
/// @file muscle_contact_loads.hpp
/// The correction loads (correction_loads.hpp) of [muscle_contact]: each
/// muscle pushed off each other one as off a collider. For every ordered
/// pair (a, b), a unit force along b's outward normal (at the closest point
/// of b's deformed boundary) on each of a's boundary nodes within two
/// margins of the closest one: the response to b catching a, or a sliding
/// along b, which the modes about the equilibrium cannot follow.

#include <Eigen/Core>

#include "model/correction_loads.hpp"
#include "model/multi_muscle_system.hpp"

namespace myofem::model {

/// The loads at the system's state (free DOFs of the system x k, the joint's
/// coordinate zero); none without contact. Names: "muscle contact: 'a' off 'b'".
CorrectionLoads muscle_contact_loads(const MultiMuscleSystem& system, const Eigen::VectorXd& state);

}  // namespace myofem::model
