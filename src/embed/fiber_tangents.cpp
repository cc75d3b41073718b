#include "embed/fiber_tangents.hpp"

#include <stdexcept>

#include "fem/hex20.hpp"

namespace myofem::embed {

FiberTangents::FiberTangents(const SurfaceEmbedding& embedding, const fem::Mesh& mesh,
                             const std::vector<int>& element_direction)
    : FiberTangents(embedding.elements(), embedding.natural_coords(), mesh, element_direction) {}

FiberTangents::FiberTangents(const std::vector<int>& elements, const SurfaceEmbedding::Positions& natural_coords,
                             const fem::Mesh& mesh, const std::vector<int>& element_direction) {
  if (static_cast<int>(element_direction.size()) != mesh.num_elements())
    throw std::invalid_argument("fiber tangents: one direction per element expected");
  if (static_cast<Eigen::Index>(elements.size()) != natural_coords.rows())
    throw std::invalid_argument("fiber tangents: one element per point expected");
  std::vector<Eigen::Triplet<double>> triplets;
  fem::hex20::ShapeGradients gradients;
  const auto num_points = static_cast<int>(elements.size());
  for (int point = 0; point < num_points; ++point) {
    const int element = elements[point];
    const int direction = element < 0 ? -1 : element_direction[element];
    if (direction < 0) continue;
    fem::hex20::shape_gradients(natural_coords.row(point).transpose(), gradients);
    for (int a = 0; a < fem::hex20::num_nodes; ++a)
      triplets.emplace_back(point, mesh.elements(element, a), gradients(a, direction));
  }
  m_gradients.resize(num_points, mesh.num_nodes());
  m_gradients.setFromTriplets(triplets.begin(), triplets.end());
}

SurfaceEmbedding::Positions FiberTangents::tangents(
    const Eigen::Ref<const SurfaceEmbedding::Positions>& node_positions) const {
  if (node_positions.rows() != m_gradients.cols())
    throw std::invalid_argument("fiber tangents: expected " + std::to_string(m_gradients.cols()) + " node rows");
  return m_gradients * node_positions;
}

}  // namespace myofem::embed
