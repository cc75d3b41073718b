#include "embed/vertex_normals.hpp"

#include <Eigen/Geometry>

#include <cassert>

namespace myofem::embed {

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> vertex_normals(
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& vertices,
    const Eigen::Ref<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>& triangles) {
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> normals =
      Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>::Zero(vertices.rows(), 3);

  // scatter each triangle's area vector to its corners
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const int a = triangles(t, 0);
    const int b = triangles(t, 1);
    const int c = triangles(t, 2);
    assert(a >= 0 && b >= 0 && c >= 0);
    assert(a < vertices.rows() && b < vertices.rows() && c < vertices.rows());
    const Eigen::Vector3d x0 = vertices.row(a).transpose();
    const Eigen::Vector3d area_vector =
        (vertices.row(b).transpose() - x0).cross(vertices.row(c).transpose() - x0);
    normals.row(a) += area_vector.transpose();
    normals.row(b) += area_vector.transpose();
    normals.row(c) += area_vector.transpose();
  }

  // normalise, leaving zero rows where nothing (or nothing net) was added;
  // the threshold is relative to the largest sum so the result is scale-free
  const double largest = normals.rows() > 0 ? normals.rowwise().norm().maxCoeff() : 0.0;
  for (Eigen::Index v = 0; v < normals.rows(); ++v) {
    const double length = normals.row(v).norm();
    if (length > 1e-14 * largest)
      normals.row(v) /= length;
    else
      normals.row(v).setZero();
  }
  return normals;
}

}  // namespace myofem::embed
