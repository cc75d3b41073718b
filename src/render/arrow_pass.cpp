#include "render/arrow_pass.hpp"

#include "render/arrow_mesh.hpp"

namespace myofem::render {

void append_arrows(const Frame& frame, int image_height, DrawList& list) {
  if (frame.arrows.empty()) return;
  const int num_sides = arrow_num_sides(frame.arrows, frame.arrow_radius, frame.camera, image_height);
  list.append_mesh(build_arrow_mesh(frame.arrows, frame.arrow_radius, frame.arrow_color, num_sides));
}

}  // namespace myofem::render
