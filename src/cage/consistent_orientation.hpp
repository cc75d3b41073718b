#pragma once
/// @file consistent_orientation.hpp
/// Makes the winding of a surface's triangles agree: across every manifold
/// edge (one shared by exactly two triangles) the two must run the edge in
/// opposite directions. A breadth-first walk over each edge-connected piece
/// flips the triangles that disagree with the piece's first one (the way
/// igl::bfs_orient does); whether a piece then faces outward is decided
/// later, from its enclosed volume (see closed_surface.hpp).

#include <vector>

#include "embed/surface_mesh.hpp"

namespace myofem::cage {

struct Orientation {
  /// #triangles index of the edge-connected piece each triangle belongs to,
  /// numbered by their lowest triangle.
  std::vector<int> piece;
  int num_pieces = 0;
  int num_flipped = 0;          ///< triangles turned over
  int num_conflicts = 0;        ///< manifold edges left inconsistent (a Moebius-like piece)
  int num_nonmanifold_edges = 0;  ///< edges of three or more triangles (not walked across)
};

/// Flips triangles in place so that each piece is consistently wound.
/// @param[in,out] triangles #triangles x 3 vertex indices
/// @param[in] num_vertices rows of the vertex table
Orientation orient_consistently(embed::SurfaceTriangles& triangles, int num_vertices);

/// Reverses every triangle of `piece` p (turns the piece inside out).
void flip_piece(embed::SurfaceTriangles& triangles, const Orientation& orientation, int piece);

}  // namespace myofem::cage
