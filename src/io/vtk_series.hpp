#pragma once
/// @file vtk_series.hpp
/// A ParaView time series: one VTK XML UnstructuredGrid (.vtu, ASCII,
/// Float64 printed to round-trip exactly) per frame and a .pvd collection
/// naming each file with its time. The FEM mesh becomes quadratic hexahedra
/// (VTK_QUADRATIC_HEXAHEDRON = 25), the fibers line cells (VTK_LINE = 3)
/// between their two nodes.
///
/// Node order: VTK's 20-node hexahedron (vtkQuadraticHexahedron: corners
/// 0-7, then mid-edges 0-1, 1-2, 2-3, 3-0, 4-5, 5-6, 6-7, 7-4, 0-4, 1-5,
/// 2-6, 3-7) happens to be the order of Abaqus/CalculiX C3D20 input decks
/// (it differs from CalculiX's .frd results order, which puts the vertical
/// mid-edges before the top ones). The permutation is derived from the two
/// tables of natural coordinates, not assumed.

#include <Eigen/Core>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "fem/mesh.hpp"

namespace myofem::io {

/// VTK node j of a quadratic hexahedron is our (C3D20) node vtk_hex20_order()[j].
const std::array<int, 20>& vtk_hex20_order();

struct VtuPointArray {
  std::string name;
  const Eigen::VectorXd* values;  ///< 3 per point, node-major
};
struct VtuCellArray {
  std::string name;
  std::vector<double> hex_values;   ///< one per hexahedron (may be all zero)
  std::vector<double> line_values;  ///< one per line
};

struct VtuFrame {
  double time = 0.0;  ///< s, also stored as field data TimeValue
  const Eigen::VectorXd* points = nullptr;  ///< 3 per point, cm
  const fem::Connectivity* hexes = nullptr;  ///< C3D20 order
  std::vector<std::pair<int, int>> lines;    ///< point indices
  std::vector<VtuPointArray> point_data;
  std::vector<VtuCellArray> cell_data;
};

/// One frame as a .vtu file (hexahedra first, then lines). Atomic.
void write_vtu(const std::string& path, const VtuFrame& frame);

/// The .pvd collection: DataSet entries (timestep, file relative to the .pvd). Atomic.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& datasets);

}  // namespace myofem::io
