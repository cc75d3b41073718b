#include "render/ground_plane.hpp"

#include <algorithm>
#include <limits>

namespace myofem::render {

GroundRect bounding(const GroundRect& first, const GroundRect& second) {
  if (first.is_empty()) return second;
  if (second.is_empty()) return first;
  return {std::min(first.x0, second.x0), std::min(first.y0, second.y0), std::max(first.x1, second.x1),
          std::max(first.y1, second.y1)};
}

GroundRect intersection(const GroundRect& first, const GroundRect& second) {
  return {std::max(first.x0, second.x0), std::max(first.y0, second.y0), std::min(first.x1, second.x1),
          std::min(first.y1, second.y1)};
}

GroundRect shadow_reach(const Eigen::Vector3d& direction,
                        const Eigen::Ref<const Eigen::Matrix3Xf, 0, Eigen::OuterStride<>>& points, double height,
                        double margin) {
  const double length = direction.norm();
  if (points.cols() == 0 || !(length > 0.0) || !(direction.z() < -1e-6 * length)) return {};
  // a point p lands at p + (height - p.z) / d.z * d
  const Eigen::Vector2d slope = direction.head<2>() / direction.z();
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (Eigen::Index point = 0; point < points.cols(); ++point) {
    const Eigen::Vector3d position = points.col(point).cast<double>();
    const Eigen::Vector2d shadow = position.head<2>() + (height - position.z()) * slope;
    low = low.cwiseMin(shadow);
    high = high.cwiseMax(shadow);
  }
  return {low.x() - margin, low.y() - margin, high.x() + margin, high.y() + margin};
}

std::vector<GroundRect> ground_around(const GroundRect& whole, const GroundRect& hole) {
  if (whole.is_empty()) return {};
  if (hole.is_empty()) return {whole};
  const GroundRect strips[4] = {{whole.x0, whole.y0, whole.x1, hole.y0},
                                {whole.x0, hole.y1, whole.x1, whole.y1},
                                {whole.x0, hole.y0, hole.x0, hole.y1},
                                {hole.x1, hole.y0, whole.x1, hole.y1}};
  std::vector<GroundRect> around;
  for (const GroundRect& strip : strips) {
    if (!strip.is_empty()) around.push_back(strip);
  }
  return around;
}

}  // namespace myofem::render
