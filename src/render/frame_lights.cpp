#include "render/frame_lights.hpp"

#include <algorithm>

namespace myofem::render {

FrameLights gather_lights(const std::vector<Light>& frame_lights) {
  FrameLights lights;
  lights.num_lights = static_cast<int>(frame_lights.size());
  const auto key = std::find_if(frame_lights.begin(), frame_lights.end(),
                                [](const Light& light) { return light.casts_shadow; });
  std::vector<const Light*> order;
  if (key != frame_lights.end()) order.push_back(&*key);
  for (const Light& light : frame_lights) {
    if (key == frame_lights.end() || &light != &*key) order.push_back(&light);
  }
  for (int light = 0; light < lights.num_lights; ++light) {
    const Light& source = *order[light];
    const Eigen::Vector3f toward = (-source.direction.normalized()).cast<float>();
    const Eigen::Vector3f radiance = (source.intensity * source.color).cast<float>();
    std::copy(toward.data(), toward.data() + 3, lights.toward.begin() + 3 * light);
    std::copy(radiance.data(), radiance.data() + 3, lights.radiance.begin() + 3 * light);
  }
  lights.key_light = key != frame_lights.end() ? 0 : -1;
  lights.key_direction = key != frame_lights.end() ? key->direction : Eigen::Vector3d::UnitZ();
  return lights;
}

Eigen::Vector3f display_to_linear(const Eigen::Vector3f& display) {
  return display.cwiseMax(0.0f).cwiseMin(1.0f).cwiseAbs2();
}

Eigen::Vector3f linear_to_display(const Eigen::Vector3f& linear) {
  return linear.cwiseMax(0.0f).cwiseMin(1.0f).cwiseSqrt();
}

}  // namespace myofem::render
