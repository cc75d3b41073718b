#include "render/color_map.hpp"

#include <algorithm>
#include <cmath>

namespace myofem::render {

Eigen::Vector3f map_color(ColorMapKind map, double t) {
  const float(*samples)[3] = map == ColorMapKind::magma      ? detail::magma_samples
                             : map == ColorMapKind::coolwarm ? detail::coolwarm_samples
                                                             : detail::viridis_samples;
  const double clamped = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  const double position = clamped * (detail::num_color_map_samples - 1);
  const int low = std::min(static_cast<int>(position), detail::num_color_map_samples - 2);
  const auto weight = static_cast<float>(position - low);
  const Eigen::Map<const Eigen::Vector3f> a(samples[low]), b(samples[low + 1]);
  return (1.0f - weight) * a + weight * b;
}

const char* color_map_name(ColorMapKind map) {
  switch (map) {
    case ColorMapKind::viridis: return "viridis";
    case ColorMapKind::magma: return "magma";
    case ColorMapKind::coolwarm: return "coolwarm";
  }
  return "viridis";
}

}  // namespace myofem::render
