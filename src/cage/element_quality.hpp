#pragma once
/// @file element_quality.hpp
/// How good a 20-node brick is, measured on its isoparametric map: the
/// Jacobian determinant at the 3 x 3 x 3 Gauss points (where a non-positive
/// one makes the stiffness meaningless), and the scaled Jacobian,
/// det J / (|dx/dxi| |dx/deta| |dx/dzeta|), which is 1 for a rectangular box
/// and falls toward 0 as the brick shears or its corners flatten (measured at
/// the Gauss points and the eight corners, where it is smallest).

#include "fem/hex20.hpp"
#include "fem/mesh.hpp"

namespace myofem::cage {

struct ElementQuality {
  double min_determinant = 0.0;      ///< smallest det J at a Gauss point, cm^3
  double min_scaled_jacobian = 0.0;  ///< at the Gauss points and corners
  double volume = 0.0;               ///< cm^3 (the 27-point rule)
};

/// @param[in] coords 20 x 3 nodal coordinates, cm
ElementQuality element_quality(const fem::hex20::NodeCoords& coords);

struct MeshQuality {
  double min_determinant = 0.0;      ///< over every element's Gauss points, cm^3
  double min_scaled_jacobian = 0.0;  ///< the worst element's
  int worst_element = -1;            ///< its index
  double volume = 0.0;               ///< cm^3
};

MeshQuality mesh_quality(const fem::Mesh& mesh);

}  // namespace myofem::cage
