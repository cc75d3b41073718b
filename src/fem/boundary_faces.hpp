#pragma once
/// @file boundary_faces.hpp
/// The outer faces of a 20-node hexahedral mesh: the element faces that no
/// other element shares. `render` draws them when no surface shows the muscle.

#include <array>
#include <vector>

#include "fem/mesh.hpp"

namespace myofem::fem {

/// One outer face: 8 node indices (rows of Mesh::nodes), the 4 corners
/// counter-clockwise seen from outside, then the 4 mid-edge nodes, the one
/// between corners i and i + 1 at 4 + i (hex20::faces order).
using BoundaryFace = std::array<int, hex20::num_face_nodes>;

/// The faces of the mesh's elements that belong to one element only, in
/// element order, then face order (S1..S6): deterministic. Faces are matched
/// by their corner nodes, so a face shared by two elements is inside.
std::vector<BoundaryFace> boundary_faces(const Mesh& mesh);

/// Six triangles per face that follow its mid-edge nodes: one at each corner
/// and two across the middle, counter-clockwise seen from outside. Indices
/// are node indices, 3 per triangle.
std::vector<int> boundary_triangles(const std::vector<BoundaryFace>& faces);

}  // namespace myofem::fem
