#pragma once
/// @file cage_containment.hpp
/// Makes the cage hold every point: each is located in the mesh (the cage
/// locator's walk), and while some lie outside, the lattice's outline is
/// pushed out where they are (lattice_push.hpp) and they are located again;
/// once none is, every point is checked once more.

#include <Eigen/Core>

#include <vector>

#include "cage/cage_lattice.hpp"
#include "cage/sweep_frame.hpp"
#include "fem/mesh.hpp"

namespace myofem::cage {

struct Containment {
  fem::Mesh mesh;        ///< the cage of the final lattice
  int num_outside = 0;   ///< points still outside when the rounds ran out
  int num_pushes = 0;    ///< rounds that pushed the outline out
};

/// @param[in,out] lattice the cage's lattice, let out where needed
/// @param[in] frame the sweep frame the lattice lives in
/// @param[in] points world positions, cm
/// @param[in] tube their tube coordinates in `frame`
/// @param[in] max_pushes rounds of pushing at most
Containment hold_points(CageLattice& lattice, const SweepFrame& frame, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<Eigen::Vector3d>& tube, int max_pushes);

}  // namespace myofem::cage
