#include "cage/section_twist.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace myofem::cage {

namespace {

constexpr double pinning = 0.02;  // first-difference stiffness: a turn needs elongated sections along it

/// 0 below a, 1 above b, a smooth square between.
double ramp(double x, double a, double b) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

}  // namespace

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

SectionOrientation section_orientation(const std::vector<Eigen::Vector2d>& points) {
  SectionOrientation out;
  const std::vector<Eigen::Vector2d> hull = convex_hull(points);
  if (hull.size() < 3) return out;
  // the polygon's area moments about a point inside it
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  for (const auto& p : hull) origin += p;
  origin /= static_cast<double>(hull.size());
  double area = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  double xx = 0.0, yy = 0.0, xy = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d p = hull[i] - origin, q = hull[(i + 1) % hull.size()] - origin;
    const double c = p[0] * q[1] - q[0] * p[1];
    area += 0.5 * c;
    first += (p + q) * c / 6.0;
    xx += (p[0] * p[0] + p[0] * q[0] + q[0] * q[0]) * c / 12.0;
    yy += (p[1] * p[1] + p[1] * q[1] + q[1] * q[1]) * c / 12.0;
    xy += (p[0] * q[1] + 2.0 * p[0] * p[1] + 2.0 * q[0] * q[1] + q[0] * p[1]) * c / 24.0;
  }
  if (!(area > 0.0)) return out;
  const Eigen::Vector2d centroid = first / area;
  Eigen::Matrix2d moments;
  moments << xx / area - centroid[0] * centroid[0], xy / area - centroid[0] * centroid[1],
      xy / area - centroid[0] * centroid[1], yy / area - centroid[1] * centroid[1];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(moments);
  const Eigen::Vector2d major = solver.eigenvectors().col(1);
  out.angle = std::atan2(major[1], major[0]);
  out.area = area;
  const double largest = solver.eigenvalues()[1];
  out.anisotropy = largest > 0.0 ? std::clamp(1.0 - solver.eigenvalues()[0] / largest, 0.0, 1.0) : 0.0;
  return out;
}

std::vector<double> smooth_twist(const std::vector<SectionOrientation>& levels, double stiffness, double prior) {
  const int n = static_cast<int>(levels.size());
  std::vector<double> out(n, 0.0);
  double largest = 0.0;
  for (const auto& l : levels) largest = std::max(largest, l.area);
  // unwrap: a direction, so mod pi, each nearest the last elongated one
  std::vector<double> angle(n, 0.0), weight(n, 0.0);
  double previous = 0.0;
  bool started = false;
  for (int j = 0; j < n; ++j) {
    const double size = largest > 0.0 ? levels[j].area / largest : 0.0;
    weight[j] = ramp(levels[j].anisotropy, 0.1, 0.3) * ramp(size, 0.2, 0.5);
    double a = levels[j].angle;
    if (started) a += M_PI * std::round((previous - a) / M_PI);
    else a -= M_PI * std::round(a / M_PI);
    angle[j] = a;
    if (weight[j] > 0.0) {
      previous = a;
      started = true;
    }
  }
  if (!started) return out;

  // (W + stiffness D2^T D2 + pinning D1^T D1 + prior 1 1^T / n^2) x = W angle
  Eigen::MatrixXd system = Eigen::MatrixXd::Constant(n, n, prior / (double(n) * n));
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    system(j, j) += weight[j];
    rhs[j] = weight[j] * angle[j];
  }
  for (int j = 1; j + 1 < n; ++j) {
    const int idx[3] = {j - 1, j, j + 1};
    const double c[3] = {1.0, -2.0, 1.0};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) system(idx[a], idx[b]) += stiffness * c[a] * c[b];
  }
  for (int j = 0; j + 1 < n; ++j) {
    system(j, j) += pinning;
    system(j + 1, j + 1) += pinning;
    system(j, j + 1) -= pinning;
    system(j + 1, j) -= pinning;
  }
  const Eigen::VectorXd x = system.ldlt().solve(rhs);
  for (int j = 0; j < n; ++j) out[j] = x[j];
  return out;
}

std::function<double(double)> twist_between_levels(std::vector<double> level_s, std::vector<double> angles) {
  return [level_s = std::move(level_s), angles = std::move(angles)](double s) {
    if (s <= level_s.front()) return angles.front();
    if (s >= level_s.back()) return angles.back();
    const auto j = static_cast<std::size_t>(std::upper_bound(level_s.begin(), level_s.end(), s) - level_s.begin()) - 1;
    const double f = (s - level_s[j]) / (level_s[j + 1] - level_s[j]);
    return (1.0 - f) * angles[j] + f * angles[j + 1];
  };
}

Eigen::Vector2d in_turned_frame(const Eigen::Vector2d& ab, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * ab[0] + s * ab[1], -s * ab[0] + c * ab[1]};
}

}  // namespace myofem::cage
