#pragma once
/// @file nodal_fiber_field.hpp
/// A value per fiber (its stretch, its force) spread to the mesh's nodes, so
/// that it can be interpolated over the elements like a displacement: a node
/// on fibers gets the mean of the fibers at it; a node of a muscle element
/// that no fiber touches (a mid-edge node of an edge across the fibers) the
/// mean of the values at its edge's two corners, which lie on fibers; any
/// other node zero.

#include <Eigen/Core>

#include <vector>

#include "fem/mesh.hpp"
#include "muscle/fiber_bundle.hpp"

namespace myofem::muscle {

/// @param[in] per_fiber one value per fiber of `fibers`
/// @param[in] muscle_elements the elements the fibers were made in
/// @return #nodes values
Eigen::VectorXd nodal_fiber_field(const fem::Mesh& mesh, const std::vector<Fiber>& fibers,
                                  const Eigen::VectorXd& per_fiber, const std::vector<int>& muscle_elements);

}  // namespace myofem::muscle
