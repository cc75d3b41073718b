#include "contact/ellipsoid_distance.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace myofem::contact {

namespace {

/// F(t) and F'(t) over the axes where the point's coordinate is non-zero
/// (the others contribute nothing to the closest point's equation).
struct Secular {
  Eigen::Vector3d e, z;  // radii, |coordinates|
  void operator()(double t, double& f, double& derivative) const {
    f = -1.0;
    derivative = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (z[i] == 0.0) continue;
      const double q = e[i] * z[i] / (e[i] * e[i] + t);
      f += q * q;
      derivative -= 2.0 * q * q / (e[i] * e[i] + t);
    }
  }
};

/// The root of the decreasing, convex F in [lo, hi] with F(lo) >= 0 >= F(hi).
double largest_root(const Secular& secular, double lo, double hi, double scale) {
  double t = lo;
  for (int it = 0; it < 200; ++it) {
    double f, derivative;
    secular(t, f, derivative);
    if (f == 0.0) return t;
    (f > 0.0 ? lo : hi) = t;
    double next = derivative < 0.0 ? t - f / derivative : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 1e-15 * scale || hi - lo <= 1e-15 * scale) return next;
    t = next;
  }
  return t;
}

}  // namespace

Eigen::Vector3d ellipsoid_closest_point(const Eigen::Vector3d& radii, const Eigen::Vector3d& y, double* lagrange) {
  const Secular secular{radii, y.cwiseAbs()};
  const Eigen::Vector3d& e = secular.e;
  const Eigen::Vector3d& z = secular.z;
  const double e_min = e.minCoeff();
  const double scale = e.maxCoeff() * std::max(e.maxCoeff(), z.maxCoeff());
  // the axes of the smallest radius, and whether the point is off their plane
  double t_lo = -e_min * e_min;
  bool off_smallest = false;
  int smallest = 0;
  for (int i = 0; i < 3; ++i) {
    if (e[i] != e_min) continue;
    smallest = i;
    if (z[i] > 0.0) {
      off_smallest = true;
      t_lo = std::max(t_lo, e_min * z[i] - e_min * e_min);  // there F >= 0
    }
  }
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double t = 0.0;
  bool solved = false;
  if (!off_smallest) {
    // on the plane of the smallest axis: the closest point may lie off it,
    // at t = -e_min^2, when the other coordinates fit (Eberly's degenerate case)
    double s = 0.0;
    for (int i = 0; i < 3; ++i)
      if (e[i] > e_min) {
        p[i] = e[i] * e[i] * z[i] / (e[i] * e[i] - e_min * e_min);
        s += (p[i] / e[i]) * (p[i] / e[i]);
      }
    if (s < 1.0) {
      p[smallest] = e_min * std::sqrt(1.0 - s);
      t = -e_min * e_min;
      solved = true;
    }
  }
  if (!solved) {
    // F(t) <= |diag(e) z|^2 / t^2 - 1 for t > 0: an upper bracket
    const double t_hi = std::max(t_lo, (e.cwiseProduct(z)).norm());
    t = largest_root(secular, t_lo, t_hi, scale);
    for (int i = 0; i < 3; ++i) p[i] = z[i] == 0.0 ? 0.0 : e[i] * e[i] * z[i] / (e[i] * e[i] + t);
  }
  if (lagrange) *lagrange = t;
  for (int i = 0; i < 3; ++i)
    if (y[i] < 0.0) p[i] = -p[i];
  return p;
}

EllipsoidDistance::EllipsoidDistance(const Eigen::Vector3d& centre, const Eigen::Vector3d& radii,
                                     const Eigen::Matrix3d& rotation)
    : m_centre(centre), m_radii(radii), m_rotation(rotation) {
  if (!(radii.minCoeff() > 0.0)) throw std::invalid_argument("EllipsoidDistance: every radius must be > 0");
}

DistanceSample EllipsoidDistance::evaluate(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d y = m_rotation.transpose() * (x - m_centre);
  const Eigen::Vector3d p = ellipsoid_closest_point(m_radii, y);
  const Eigen::Vector3d inverse_square = m_radii.cwiseProduct(m_radii).cwiseInverse();
  const bool inside = (y.cwiseProduct(m_radii.cwiseInverse())).squaredNorm() < 1.0;

  DistanceSample s;
  s.distance = (inside ? -1.0 : 1.0) * (y - p).norm();
  // the surface normal at p is exact even when y is (nearly) on the surface
  const Eigen::Vector3d gradient = inverse_square.cwiseProduct(p);
  const Eigen::Vector3d n = gradient.normalized();
  s.normal = m_rotation * n;

  // grad of the normal: the shape operator S = P D P / |D p| at p (principal
  // curvatures kappa on the tangent plane), transported to the offset
  // surface: H = S (I + d S)^-1 = sum kappa / (1 + d kappa) t t^T
  const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Matrix3d shape_operator =
      projector * inverse_square.asDiagonal() * projector / gradient.norm();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(shape_operator);
  Eigen::Matrix3d local = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const double kappa = eigen.eigenvalues()[k];
    if (std::abs(kappa) < 1e-14) continue;  // the normal direction
    // at the centre of curvature (the medial axis) the field has a ridge
    const double denominator = std::max(1.0 + s.distance * kappa, 1e-9);
    local += kappa / denominator * eigen.eigenvectors().col(k) * eigen.eigenvectors().col(k).transpose();
  }
  s.hessian = m_rotation * local * m_rotation.transpose();
  return s;
}

}  // namespace myofem::contact
