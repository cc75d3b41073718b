#pragma once
/// @file tension_length.hpp
/// The paper's tension-length experiment (section 5.1, Fig. 13): the clamp
/// tendons are set to a series of lengths; at each, the passive (a = 0) and
/// fully active (a = 1) isometric equilibria are found by Newton (never by
/// integrating dynamics), and the clamp's reaction is the muscle force.

#include <vector>

#include "model/muscle_system.hpp"

namespace myofem::model {

struct TensionLengthPoint {
  double length_norm;                ///< set length / rest length
  double fiber_length_passive_norm;  ///< mean l / l0, passive
  double fiber_length_active_norm;   ///< mean l / l0, fully active
  double passive_force;              ///< dyne
  double total_force;                ///< dyne
  double active_force;               ///< total - passive, dyne
};

/// The paper's series of set lengths: `num_lengths` evenly from 0.5 to 1.6
/// rest lengths, then the rest length itself (its force is F0's check).
/// @param[in] num_lengths >= 2
std::vector<double> tension_length_series(int num_lengths);

/// @param[in] system the muscle, whose activation is ignored (0 and 1 are used)
/// @param[in] clamp_group tendon group moved along the muscle axis to set the length
/// @param[in] length_norms set lengths / rest length, any order
/// @return one point per length, in increasing length
std::vector<TensionLengthPoint> run_tension_length(const MuscleSystem& system, int clamp_group,
                                                   std::vector<double> length_norms, double max_isometric_force);

/// Unit vector from the other tendon groups' anchors to the clamp group's, and
/// the muscle's rest length between their attachment nodes along it, cm.
struct MuscleAxis {
  Eigen::Vector3d direction;
  double rest_length;
};
MuscleAxis muscle_axis(const MuscleSystem& system, int clamp_group);

}  // namespace myofem::model
