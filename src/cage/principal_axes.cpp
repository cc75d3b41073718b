#include "cage/principal_axes.hpp"

#include <Eigen/Eigenvalues>

#include <Eigen/Geometry>

#include <cmath>

namespace myofem::cage {

PrincipalAxes principal_axes(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles) {
  PrincipalAxes out;
  double area = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  // moments about a point near the surface keep the sums well conditioned
  const Eigen::Vector3d origin = vertices.rows() > 0 ? Eigen::Vector3d(vertices.colwise().mean().transpose())
                                                     : Eigen::Vector3d::Zero();
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const Eigen::Vector3d p0 = vertices.row(triangles(t, 0)).transpose() - origin;
    const Eigen::Vector3d p1 = vertices.row(triangles(t, 1)).transpose() - origin;
    const Eigen::Vector3d p2 = vertices.row(triangles(t, 2)).transpose() - origin;
    const double a = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    const Eigen::Vector3d c = (p0 + p1 + p2) / 3.0;
    area += a;
    first += a * c;
    // the exact integral of x x^T over the triangle: A/12 (sum p p^T + 9 c c^T)
    second += a / 12.0 * (p0 * p0.transpose() + p1 * p1.transpose() + p2 * p2.transpose() + 9.0 * c * c.transpose());
  }
  if (!(area > 0.0)) {
    out.centre = origin;
    return out;
  }
  const Eigen::Vector3d mean = first / area;
  const Eigen::Matrix3d covariance = second / area - mean * mean.transpose();
  out.centre = origin + mean;

  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // ascending eigenvalues: reverse them
  for (int k = 0; k < 3; ++k) {
    out.variances[k] = std::max(0.0, solver.eigenvalues()[2 - k]);
    Eigen::Vector3d axis = solver.eigenvectors().col(2 - k);
    int largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    if (axis[largest] < 0.0) axis = -axis;
    out.axes.col(k) = axis;
  }
  out.axes.col(2) = out.axes.col(0).cross(out.axes.col(1)).normalized();
  return out;
}

}  // namespace myofem::cage
