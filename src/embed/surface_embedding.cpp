#include "embed/surface_embedding.hpp"

#include <cmath>
#include <stdexcept>

#include "embed/point_location.hpp"
#include "util/errors.hpp"
#include "util/number_format.hpp"

namespace myofem::embed {

namespace {

std::string format_length(double value) { return format_number(value, 3); }

std::string format_position(const Eigen::Vector3d& x) {
  return "(" + format_fixed(x[0], 3) + ", " + format_fixed(x[1], 3) + ", " + format_fixed(x[2], 3) + ")";
}

}  // namespace

SurfaceEmbedding SurfaceEmbedding::embed(const fem::Mesh& rest_mesh, const TriangleMesh& surface,
                                         double tolerance,
                                         const std::string& surface_name_for_errors) {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw std::invalid_argument("SurfaceEmbedding::embed: tolerance must be finite and >= 0");
  const std::string prefix = "surface '" + surface_name_for_errors + "': ";
  if (rest_mesh.num_elements() == 0)
    throw InputError(SourceLocation{}, prefix + "the mesh to embed it in has no elements");

  const PointLocator locator(rest_mesh);
  const int num_vertices = surface.num_vertices();

  SurfaceEmbedding out;
  out.m_elements.assign(static_cast<std::size_t>(num_vertices), -1);
  out.m_natural_coords.resize(num_vertices, 3);
  out.m_outside_distances.resize(num_vertices);

  // locate every vertex, counting those too far out
  int num_too_far = 0;
  double worst = 0.0;
  Eigen::Vector3d worst_position = Eigen::Vector3d::Zero();
  for (int v = 0; v < num_vertices; ++v) {
    const Eigen::Vector3d position = surface.vertices.row(v).transpose();
    const MeshLocation location = locator.locate(position, tolerance);
    out.m_elements[v] = location.element;
    out.m_natural_coords.row(v) = location.xi.transpose();
    out.m_outside_distances[v] = location.distance;
    if (!location.inside) ++out.m_num_outside;
    if (location.distance > tolerance) {
      ++num_too_far;
      if (location.distance > worst) {
        worst = location.distance;
        worst_position = position;
      }
    }
  }
  if (num_too_far > 0)
    throw InputError(SourceLocation{},
                     prefix + std::to_string(num_too_far) +
                         (num_too_far == 1 ? " vertex lies" : " vertices lie") +
                         " outside the mesh by more than " + format_length(tolerance) +
                         " cm (worst " + format_length(worst) + " cm); the farthest is at " +
                         format_position(worst_position) + " cm");

  // the weights: row v holds N_i(xi_v) at the columns of its element's nodes
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(num_vertices) * fem::hex20::num_nodes);
  fem::hex20::ShapeValues values;
  for (int v = 0; v < num_vertices; ++v) {
    fem::hex20::shape_functions(out.m_natural_coords.row(v).transpose(), values);
    for (int i = 0; i < fem::hex20::num_nodes; ++i)
      triplets.emplace_back(v, rest_mesh.elements(out.m_elements[v], i), values[i]);
  }
  out.m_interpolation.resize(num_vertices, rest_mesh.num_nodes());
  out.m_interpolation.setFromTriplets(triplets.begin(), triplets.end());
  return out;
}

SurfaceEmbedding::Positions SurfaceEmbedding::deform(
    const Eigen::Ref<const Positions>& current_node_positions) const {
  if (current_node_positions.rows() != m_interpolation.cols())
    throw std::invalid_argument("SurfaceEmbedding::deform: expected " +
                                std::to_string(m_interpolation.cols()) + " node rows, got " +
                                std::to_string(current_node_positions.rows()));
  return m_interpolation * current_node_positions;
}

}  // namespace myofem::embed
