#include "render/frame.hpp"

namespace myofem::render {

std::vector<Light> default_lights() {
  Light key;
  key.direction = {0.45, 0.6, -1.0};
  key.intensity = 1.0;
  key.casts_shadow = true;
  Light fill;
  fill.direction = {-0.7, 0.2, -0.35};
  fill.intensity = 0.35;
  fill.casts_shadow = false;
  return {key, fill};
}

}  // namespace myofem::render
