#pragma once
/// @file hex20.hpp
/// The 20-node serendipity hexahedron in CalculiX/Abaqus C3D20 node order.
/// All of the element's topology (node natural coordinates, edges, faces)
/// lives in the tables here; nothing else in the code hard-codes it.

#include <Eigen/Core>

#include <array>

namespace myofem::fem::hex20 {

inline constexpr int num_nodes = 20;
inline constexpr int num_corners = 8;
inline constexpr int num_edges = 12;
inline constexpr int num_faces = 6;
inline constexpr int num_face_nodes = 8;
inline constexpr int dim = 3;
inline constexpr int num_dofs = num_nodes * dim;

/// 20 x 3 nodal coordinates of one element (reference or current), cm.
using NodeCoords = Eigen::Matrix<double, num_nodes, dim, Eigen::RowMajor>;
/// 20 shape function values.
using ShapeValues = Eigen::Matrix<double, num_nodes, 1>;
/// 20 x 3 shape function derivatives, dN_i/dxi_j (or dN_i/dx_j).
using ShapeGradients = Eigen::Matrix<double, num_nodes, dim, Eigen::RowMajor>;
/// 60 x 60 element matrix in node-major order (node 0 x,y,z, node 1 x,y,z, ...).
using ElementMatrix = Eigen::Matrix<double, num_dofs, num_dofs>;
/// 60 element vector in node-major order.
using ElementVector = Eigen::Matrix<double, num_dofs, 1>;

/// Natural coordinates (xi, eta, zeta) of each node, entries in {-1, 0, 1}.
extern const std::array<std::array<int, dim>, num_nodes> natural_coords;

/// An edge: its two corner nodes and the mid-edge node between them.
struct Edge {
  int first;
  int mid;
  int second;
};
/// The 12 edges; edges 8..11 run along zeta (the element's third direction).
extern const std::array<Edge, num_edges> edges;
/// Indices into `edges` of the edges that run along natural direction d.
extern const std::array<std::array<int, 4>, dim> edges_along;

/// The 6 faces as 8 nodes each (4 corners counter-clockwise seen from outside,
/// then the 4 mid-edge nodes): zeta = -1, zeta = +1, eta = -1, xi = +1,
/// eta = +1, xi = -1 (the faces Abaqus calls S1..S6).
extern const std::array<std::array<int, num_face_nodes>, num_faces> faces;

/// Shape function values N_i(xi).
/// @param[in] xi natural coordinates
/// @param[out] values 20 shape function values
void shape_functions(const Eigen::Vector3d& xi, ShapeValues& values);

/// Shape function derivatives dN_i/dxi_j.
/// @param[in] xi natural coordinates
/// @param[out] gradients 20 x 3 derivatives
void shape_gradients(const Eigen::Vector3d& xi, ShapeGradients& gradients);

}  // namespace myofem::fem::hex20
