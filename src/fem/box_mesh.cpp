#include "fem/box_mesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace myofem::fem {

Mesh generate_box(const Eigen::Vector3d& size, const Eigen::Vector3i& divisions,
                  const Eigen::Vector3d& origin) {
  if ((divisions.array() < 1).any() || (size.array() <= 0.0).any())
    throw std::invalid_argument("generate_box: sizes must be > 0 and divisions >= 1");

  // nodes live on the half-step grid; a serendipity node has at most one odd index
  const Eigen::Vector3i half = 2 * divisions;
  auto grid_index = [&](int i, int j, int k) { return i + (half[0] + 1) * (j + (half[1] + 1) * k); };
  std::vector<int> node_of_grid(static_cast<std::size_t>(half[0] + 1) * (half[1] + 1) * (half[2] + 1), -1);

  Mesh mesh;
  std::vector<Eigen::Vector3d> coords;
  for (int k = 0; k <= half[2]; ++k)
    for (int j = 0; j <= half[1]; ++j)
      for (int i = 0; i <= half[0]; ++i) {
        if ((i % 2) + (j % 2) + (k % 2) > 1) continue;
        node_of_grid[grid_index(i, j, k)] = static_cast<int>(coords.size());
        coords.emplace_back(origin + Eigen::Vector3d(size[0] * i / half[0], size[1] * j / half[1],
                                                     size[2] * k / half[2]));
      }
  mesh.nodes.resize(static_cast<Eigen::Index>(coords.size()), 3);
  for (std::size_t n = 0; n < coords.size(); ++n) {
    mesh.nodes.row(static_cast<Eigen::Index>(n)) = coords[n].transpose();
    mesh.node_ids.push_back(static_cast<long>(n) + 1);
  }

  mesh.elements.resize(divisions.prod(), hex20::num_nodes);
  int e = 0;
  for (int ez = 0; ez < divisions[2]; ++ez)
    for (int ey = 0; ey < divisions[1]; ++ey)
      for (int ex = 0; ex < divisions[0]; ++ex, ++e) {
        for (int a = 0; a < hex20::num_nodes; ++a) {
          const auto& c = hex20::natural_coords[a];
          mesh.elements(e, a) = node_of_grid[grid_index(2 * ex + 1 + c[0], 2 * ey + 1 + c[1], 2 * ez + 1 + c[2])];
        }
        mesh.element_ids.push_back(e + 1);
      }

  // face sets, ALL and EALL
  const char* face_names[3][2] = {{"XMIN", "XMAX"}, {"YMIN", "YMAX"}, {"ZMIN", "ZMAX"}};
  for (int k = 0; k <= half[2]; ++k)
    for (int j = 0; j <= half[1]; ++j)
      for (int i = 0; i <= half[0]; ++i) {
        const int n = node_of_grid[grid_index(i, j, k)];
        if (n < 0) continue;
        const int idx[3] = {i, j, k};
        const bool mid_edge = (i % 2) + (j % 2) + (k % 2) == 1;
        for (int d = 0; d < 3; ++d)
          for (int side = 0; side < 2; ++side) {
            if (idx[d] != (side == 0 ? 0 : half[d])) continue;
            mesh.node_sets[face_names[d][side]].push_back(n);
            const std::string face = face_names[d][side];
            mesh.node_sets[face + (mid_edge ? "_MIDEDGE" : "_CORNERS")].push_back(n);
          }
      }
  for (auto& [name, set] : mesh.node_sets) std::sort(set.begin(), set.end());
  auto& all = mesh.node_sets["ALL"];
  for (int n = 0; n < mesh.num_nodes(); ++n) all.push_back(n);
  auto& eall = mesh.element_sets["EALL"];
  for (int i = 0; i < mesh.num_elements(); ++i) eall.push_back(i);
  return mesh;
}

}  // namespace myofem::fem
