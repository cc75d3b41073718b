#include "contact/point_triangle_distance.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <vector>

namespace myofem::contact {

namespace {

using Jacobian = Eigen::Matrix<double, 3, 12>;  // d (a 3-vector) / d y

/// The cross-product matrix [a]_x, [a]_x b = a x b.
Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

/// The corners (0, 1, 2) that span the closest feature, in order.
std::vector<int> feature_corners(TriangleFeature feature) {
  switch (feature) {
    case TriangleFeature::face:
      return {0, 1, 2};
    case TriangleFeature::edge0:
      return {0, 1};
    case TriangleFeature::edge1:
      return {1, 2};
    case TriangleFeature::edge2:
      return {2, 0};
    case TriangleFeature::corner0:
      return {0};
    case TriangleFeature::corner1:
      return {1};
    default:
      return {2};
  }
}

/// Barycentric weights of q on the feature spanned by `corners`.
Eigen::Vector3d feature_weights(const Eigen::Vector3d corner[3], const std::vector<int>& corners,
                                const Eigen::Vector3d& q) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  if (corners.size() == 1) {
    w[corners[0]] = 1.0;
    return w;
  }
  if (corners.size() == 2) {
    const Eigen::Vector3d e = corner[corners[1]] - corner[corners[0]];
    const double length2 = e.squaredNorm();
    const double t = length2 > 0.0 ? (q - corner[corners[0]]).dot(e) / length2 : 0.0;
    w[corners[0]] = 1.0 - t;
    w[corners[1]] = t;
    return w;
  }
  // areas of the sub-triangles opposite each corner, against the whole
  const Eigen::Vector3d cross = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
  const double area2 = cross.squaredNorm();
  for (int i = 0; i < 3; ++i)
    w[i] = (corner[(i + 1) % 3] - q).cross(corner[(i + 2) % 3] - q).dot(cross) / area2;
  return w;
}

}  // namespace

PointTriangleDistance point_triangle_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& p0,
                                              const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                              const TrianglePoint& closest, const Eigen::Vector3d& pseudo_normal,
                                              bool with_hessian) {
  const Eigen::Vector3d corner[3] = {p0, p1, p2};
  const std::vector<int> corners = feature_corners(closest.feature);
  const Eigen::Vector3d face_cross = (p1 - p0).cross(p2 - p0);
  const bool on_face = closest.feature == TriangleFeature::face && face_cross.norm() > 0.0;

  PointTriangleDistance out;
  out.weights = on_face || corners.size() < 3 ? feature_weights(corner, corners, closest.point)
                                              : Eigen::Vector3d(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
  const Eigen::Vector3d q = out.weights[0] * p0 + out.weights[1] * p1 + out.weights[2] * p2;
  const Eigen::Vector3d r = x - q;
  const double length = r.norm();
  bool singular = false;
  double sign = 1.0;
  if (on_face) {
    out.normal = face_cross.normalized();
    out.distance = out.normal.dot(r);
  } else {
    sign = r.dot(pseudo_normal) < 0.0 ? -1.0 : 1.0;
    // x on the edge or corner itself, or a face without area: no curvature to speak of
    singular = !(length > 1e-12) || closest.feature == TriangleFeature::face;
    out.normal = singular ? Eigen::Vector3d(pseudo_normal.normalized()) : Eigen::Vector3d(sign * r / length);
    out.distance = sign * length;
  }
  out.gradient.head<3>() = out.normal;
  for (int i = 0; i < 3; ++i) out.gradient.segment<3>(3 + 3 * i) = -out.weights[i] * out.normal;
  if (!with_hessian || singular) return out;

  // dr/dy at fixed weights: [I, -w0 I, -w1 I, -w2 I]
  Jacobian dr_fixed = Jacobian::Zero();
  dr_fixed.leftCols<3>().setIdentity();
  for (int i = 0; i < 3; ++i) dr_fixed.block<3, 3>(0, 3 + 3 * i) = -out.weights[i] * Eigen::Matrix3d::Identity();

  // the feature's own coordinates lambda (q = p_c0 + E lambda) from E^T r = 0:
  // d lambda = G^-1 (dE^T r + E^T dr_fixed), G = E^T E
  const int k = static_cast<int>(corners.size()) - 1;
  Eigen::Matrix<double, 12, 3> dlambda_t = Eigen::Matrix<double, 12, 3>::Zero();  // columns: d lambda_j / dy
  Eigen::Matrix<double, 3, 2> edges = Eigen::Matrix<double, 3, 2>::Zero();
  if (k > 0) {
    Eigen::Matrix<double, 2, 12> rhs = Eigen::Matrix<double, 2, 12>::Zero();
    for (int j = 0; j < k; ++j) {
      edges.col(j) = corner[corners[j + 1]] - corner[corners[0]];
      rhs.row(j) = edges.col(j).transpose() * dr_fixed;
      rhs.block<1, 3>(j, 3 + 3 * corners[j + 1]) += r.transpose();
      rhs.block<1, 3>(j, 3 + 3 * corners[0]) -= r.transpose();
    }
    const Eigen::MatrixXd gram = edges.leftCols(k).transpose() * edges.leftCols(k);
    dlambda_t.leftCols(k) = (gram.inverse() * rhs.topRows(k)).transpose();
  }
  // dw/dy: w_c(j+1) = lambda_j, w_c0 = 1 - sum lambda
  Eigen::Matrix<double, 3, 12> dw = Eigen::Matrix<double, 3, 12>::Zero();
  for (int j = 0; j < k; ++j) {
    dw.row(corners[j + 1]) += dlambda_t.col(j).transpose();
    dw.row(corners[0]) -= dlambda_t.col(j).transpose();
  }

  Jacobian dn;
  const Eigen::Matrix3d tangential = Eigen::Matrix3d::Identity() - out.normal * out.normal.transpose();
  if (on_face) {
    // dN/dp_i = [p_(i+2) - p_(i+1)]_x, and dn = (I - n n^T) dN / |N|; n does not depend on x
    dn.leftCols<3>().setZero();
    for (int i = 0; i < 3; ++i)
      dn.block<3, 3>(0, 3 + 3 * i) = tangential * cross_matrix(corner[(i + 2) % 3] - corner[(i + 1) % 3]);
    dn.rightCols<9>() /= face_cross.norm();
  } else {
    const Jacobian dr = dr_fixed - edges.leftCols(k) * dlambda_t.leftCols(k).transpose();
    dn = sign * tangential * dr / length;
  }

  out.hessian.topRows<3>() = dn;
  for (int i = 0; i < 3; ++i)
    out.hessian.middleRows<3>(3 + 3 * i) = -out.weights[i] * dn - out.normal * dw.row(i);
  return out;
}

}  // namespace myofem::contact
