#pragma once
/// @file cage_locator.hpp
/// Finds which brick of a cage holds a point, fast, from the point's tube
/// coordinates: the level interval gives the column of bricks and a first
/// zeta, the section at the nearest level the brick across and a first
/// (xi, eta); Newton's inversion of the isoparametric map then settles it,
/// walking to the neighbouring brick when the point lies beyond a face
/// between two. What the walk cannot settle goes to the general search
/// (embed::PointLocator). Checking the ~50,000 vertices of a real muscle
/// this way costs a few Newton steps each.

#include <Eigen/Core>

#include <memory>

#include "cage/cage_lattice.hpp"
#include "embed/point_location.hpp"
#include "fem/mesh.hpp"

namespace myofem::cage {

class CageLocator {
 public:
  /// @param[in] mesh the cage (cage_mesh of `lattice`), referred to, not copied
  /// @param[in] lattice its lattice, referred to, not copied
  CageLocator(const fem::Mesh& mesh, const CageLattice& lattice);
  ~CageLocator();

  struct Location {
    bool inside = false;
    double distance = 0.0;  ///< 0 inside; else to the nearest brick, cm
    int element = -1;       ///< the brick that holds the point, or the one it lies nearest outside
    Eigen::Vector3d xi = Eigen::Vector3d::Zero();  ///< in it; for a point outside, its nearest point's (in the cube)
  };
  /// @param[in] point world position, cm
  /// @param[in] tube its tube coordinates (s, a, b) in the cage's sweep frame
  Location locate(const Eigen::Vector3d& point, const Eigen::Vector3d& tube) const;

 private:
  int element_index(int ia, int kb, int jc) const;
  const fem::Mesh& m_mesh;
  const CageLattice& m_lattice;
  mutable std::unique_ptr<embed::PointLocator> m_general;  ///< built when first needed
};

}  // namespace myofem::cage
