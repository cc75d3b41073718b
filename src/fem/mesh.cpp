#include "fem/mesh.hpp"

namespace myofem::fem {

hex20::NodeCoords Mesh::element_coords(int element) const {
  hex20::NodeCoords coords;
  for (int i = 0; i < hex20::num_nodes; ++i) coords.row(i) = nodes.row(elements(element, i));
  return coords;
}

}  // namespace myofem::fem
