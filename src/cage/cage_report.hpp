#pragma once
/// @file cage_report.hpp
/// The one JSON object `myofem cage` prints on stdout: what was caged, the
/// cage's counts, how tight and how good it is, and how long it took.

#include <string>

#include "cage/cage_job.hpp"

namespace myofem::cage {

/// The report, one object with keys in a fixed order:
/// surface, unit, vertices, triangles, holes, bricks [A, B, C], nodes,
/// elements, dofs, length_cm, surface_volume_cm3, cage_volume_cm3,
/// volume_ratio, worst_scaled_jacobian, min_jacobian_cm3,
/// vertices_outside, pushes, node_sets {name: count}, fiber_angle_deg
/// (with a fiber direction), max_isometric_force_dyn, build_seconds, and
/// warnings [...].
std::string cage_report(const CagedMuscle& muscle, const CageJob& job);

/// A JSON string literal.
std::string json_string(const std::string& text);

}  // namespace myofem::cage
