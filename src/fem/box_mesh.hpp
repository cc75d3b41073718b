#pragma once
/// @file box_mesh.hpp
/// A structured mesh of 20-node bricks filling an axis-aligned box, for scenes
/// that need no mesh file (the paper's frog is 1 x 1 x 4 bricks).

#include <Eigen/Core>

#include "fem/mesh.hpp"

namespace myofem::fem {

/// Generates the box [origin, origin + size] in divisions[0] x divisions[1] x
/// divisions[2] bricks; natural axes xi, eta, zeta follow x, y, z.
/// Node and element ids start at 1, nodes ordered x fastest, then y, then z.
/// Node sets: XMIN, XMAX, YMIN, YMAX, ZMIN, ZMAX (the six faces), the
/// corner and mid-edge nodes of each face (XMIN_CORNERS, XMIN_MIDEDGE, ...)
/// and ALL; element set EALL.
/// @param[in] size edge lengths, cm, each > 0
/// @param[in] divisions bricks per direction, each >= 1
/// @param[in] origin the corner with the smallest coordinates, cm
Mesh generate_box(const Eigen::Vector3d& size, const Eigen::Vector3i& divisions,
                  const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

}  // namespace myofem::fem
