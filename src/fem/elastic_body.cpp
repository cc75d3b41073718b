#include "fem/elastic_body.hpp"

#include "fem/element_matrices.hpp"
#include "util/errors.hpp"
#include "util/number_format.hpp"
#include "util/profiler.hpp"

namespace myofem::fem {

namespace {

std::vector<std::vector<PointShape>> checked_shapes(const Mesh& mesh, int points_per_direction) {
  MYOFEM_PROFILE_SCOPE("assembly.shapes");
  const auto rule = gauss_hex(points_per_direction);
  std::vector<std::vector<PointShape>> shapes(mesh.num_elements());
  for (int e = 0; e < mesh.num_elements(); ++e) {
    const hex20::NodeCoords coords = mesh.element_coords(e);
    if (const auto bad = find_invalid_jacobian(coords, rule)) {
      const std::string det = format_number(bad->determinant, 3);
      const char* kind = bad->determinant < 0 ? "inverted" : "degenerate";
      throw InputError(mesh.source_file, 0,
                       "element " + std::to_string(mesh.element_ids[e]) + " is " + kind +
                           ": det(J) = " + det + " at natural point " + format_natural_point(bad->xi));
    }
    shapes[e] = reference_shapes(coords, rule);
  }
  return shapes;
}

}  // namespace

ElasticBody::ElasticBody(Mesh mesh, const MaterialConstants& material,
                         const std::vector<int>& fixed_dofs, int points_per_direction)
    : m_mesh(std::move(mesh)),
      m_material(material),
      m_elasticity(isotropic_elasticity(material.youngs_modulus, material.poisson_ratio)),
      m_dofs(m_mesh.num_nodes(), fixed_dofs),
      m_shapes(checked_shapes(m_mesh, points_per_direction)) {}

const SparseAssembler& ElasticBody::assembler() const {
  std::call_once(m_assembler_built, [this] { m_assembler = std::make_unique<const SparseAssembler>(m_mesh, m_dofs); });
  return *m_assembler;
}

SparseMatrix ElasticBody::stiffness() const {
  MYOFEM_PROFILE_SCOPE("assembly.stiffness");
  const SparseAssembler& assembler = this->assembler();
  SparseMatrix k = assembler.zero_matrix();
  hex20::ElementMatrix ke;
  for (int e = 0; e < m_mesh.num_elements(); ++e) {
    element_stiffness(m_shapes[e], m_elasticity, ke);
    assembler.add_element_matrix(e, ke, k);
  }
  return k;
}

SparseMatrix ElasticBody::consistent_mass() const {
  MYOFEM_PROFILE_SCOPE("assembly.mass");
  const SparseAssembler& assembler = this->assembler();
  SparseMatrix m = assembler.zero_matrix();
  hex20::ElementMatrix me;
  for (int e = 0; e < m_mesh.num_elements(); ++e) {
    element_consistent_mass(m_shapes[e], m_material.density, me);
    assembler.add_element_matrix(e, me, m);
  }
  return m;
}

Eigen::VectorXd ElasticBody::lumped_mass() const {
  const SparseAssembler& assembler = this->assembler();
  Eigen::VectorXd m = Eigen::VectorXd::Zero(m_dofs.num_free());
  hex20::ElementVector me;
  for (int e = 0; e < m_mesh.num_elements(); ++e) {
    element_lumped_mass(m_shapes[e], m_material.density, me);
    assembler.add_element_vector(e, me, m);
  }
  return m;
}

SparseMatrix ElasticBody::lumped_mass_matrix() const {
  MYOFEM_PROFILE_SCOPE("assembly.lumped_mass");
  return assembler().diagonal_matrix(lumped_mass());
}

std::vector<double> ElasticBody::lumped_node_masses(const std::vector<int>& nodes) const {
  std::vector<double> mass(static_cast<std::size_t>(m_mesh.num_nodes()), 0.0);
  std::vector<bool> wanted(static_cast<std::size_t>(m_mesh.num_nodes()), false);
  for (int node : nodes) wanted[static_cast<std::size_t>(node)] = true;
  hex20::ElementVector me;
  for (int e = 0; e < m_mesh.num_elements(); ++e) {
    bool touches = false;
    for (int a = 0; a < hex20::num_nodes && !touches; ++a) touches = wanted[static_cast<std::size_t>(m_mesh.elements(e, a))];
    if (!touches) continue;
    element_lumped_mass(m_shapes[e], m_material.density, me);
    for (int a = 0; a < hex20::num_nodes; ++a) mass[static_cast<std::size_t>(m_mesh.elements(e, a))] += me[3 * a];
  }
  std::vector<double> result;
  for (int node : nodes) result.push_back(mass[static_cast<std::size_t>(node)]);
  return result;
}

Eigen::VectorXd ElasticBody::body_force(const Eigen::Vector3d& acceleration) const {
  const SparseAssembler& assembler = this->assembler();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m_dofs.num_free());
  hex20::ElementVector fe;
  for (int e = 0; e < m_mesh.num_elements(); ++e) {
    element_body_force(m_shapes[e], m_material.density, acceleration, fe);
    assembler.add_element_vector(e, fe, f);
  }
  return f;
}

Eigen::VectorXd ElasticBody::stiffness_times(const Eigen::VectorXd& full_displacement) const {
  const SparseAssembler& assembler = this->assembler();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m_dofs.num_free());
  hex20::ElementMatrix ke;
  hex20::ElementVector ue;
  for (int e = 0; e < m_mesh.num_elements(); ++e) {
    for (int a = 0; a < hex20::num_nodes; ++a)
      ue.segment<3>(3 * a) = full_displacement.segment<3>(3 * m_mesh.elements(e, a));
    if (ue.isZero(0.0)) continue;
    element_stiffness(m_shapes[e], m_elasticity, ke);
    assembler.add_element_vector(e, ke * ue, f);
  }
  return f;
}

double ElasticBody::total_mass() const {
  double volume = 0.0;
  for (const auto& s : m_shapes) volume += element_volume(s);
  return m_material.density * volume;
}

}  // namespace myofem::fem
