#pragma once
/// @file vertex_normals.hpp
/// Area-weighted vertex normals of a triangle mesh, recomputed every frame
/// from the deformed positions.

#include <Eigen/Core>

namespace myofem::embed {

/// Unit normal at each vertex: the normalised sum of the (unnormalised) normals
/// of the triangles around it,
/// \f$ n_v = \frac{\sum_{t \ni v} (x_1 - x_0) \times (x_2 - x_0)}
///               {\lVert \sum_{t \ni v} (x_1 - x_0) \times (x_2 - x_0) \rVert} \f$,
/// so each triangle counts with twice its area. Counter-clockwise triangles
/// seen from outside give outward normals. A vertex in no triangle, or whose
/// triangles cancel or are degenerate, gets (0, 0, 0).
/// @param[in] vertices #vertices x 3 positions, cm (any unit: normals are
///   scale-free)
/// @param[in] triangles #triangles x 3 vertex indices, each in [0, #vertices)
/// @return #vertices x 3 unit normals (or zero rows)
Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> vertex_normals(
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& vertices,
    const Eigen::Ref<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>& triangles);

}  // namespace myofem::embed
