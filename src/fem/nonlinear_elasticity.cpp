#include "fem/nonlinear_elasticity.hpp"

#include <string>

#include "util/errors.hpp"
#include "util/number_format.hpp"

namespace myofem::fem {

NonlinearElasticity::NonlinearElasticity(const ElasticBody& body, Model model)
    : m_body(body),
      m_model(model),
      m_law(neo_hookean_from_youngs(body.material().youngs_modulus, body.material().poisson_ratio)) {
  if (m_model != Model::corotational) return;
  const ElasticityMatrix elasticity =
      isotropic_elasticity(body.material().youngs_modulus, body.material().poisson_ratio);
  const Mesh& mesh = body.mesh();
  m_corotational.reserve(static_cast<std::size_t>(mesh.num_elements()));
  for (int e = 0; e < mesh.num_elements(); ++e)
    m_corotational.push_back(make_corotational_element(mesh.element_coords(e), body.shapes(e), elasticity));
}

void NonlinearElasticity::element_terms(int element, const Eigen::VectorXd& full_displacement,
                                        hex20::ElementVector& force,
                                        hex20::ElementMatrix* tangent) const {
  const Mesh& mesh = m_body.mesh();
  hex20::NodeCoords displacement;
  for (int a = 0; a < hex20::num_nodes; ++a)
    displacement.row(a) = full_displacement.segment<3>(3 * mesh.elements(element, a)).transpose();
  element_force_and_tangent(element, displacement, force, tangent);
}

void NonlinearElasticity::element_force_and_tangent(int element, const hex20::NodeCoords& displacement,
                                                    hex20::ElementVector& force,
                                                    hex20::ElementMatrix* tangent) const {
  const Mesh& mesh = m_body.mesh();
  const double smallest =
      m_model == Model::neo_hookean
          ? neo_hookean_element(m_body.shapes(element), m_law, displacement, force, tangent)
          : corotational_element(m_corotational[static_cast<std::size_t>(element)],
                                 m_body.shapes(element), displacement, force, tangent);
  if (!(smallest > 0.0)) {
    throw SolverError("element " + std::to_string(mesh.element_ids[element]) + " inverted (J = " +
                      format_number(smallest, 3) + ")");
  }
}

void NonlinearElasticity::internal_force(const Eigen::VectorXd& full_displacement,
                                         Eigen::VectorXd& free_force) const {
  free_force.setZero(m_body.dofs().num_free());
  add_internal_force(full_displacement, free_force);
}

void NonlinearElasticity::add_internal_force(const Eigen::VectorXd& full_displacement,
                                             Eigen::VectorXd& free_force) const {
  hex20::ElementVector force;
  for (int e = 0; e < m_body.mesh().num_elements(); ++e) {
    element_terms(e, full_displacement, force, nullptr);
    m_body.assembler().add_element_vector(e, force, free_force);
  }
}

void NonlinearElasticity::add_tangent(const Eigen::VectorXd& full_displacement, SparseMatrix& target,
                                      double scale) const {
  hex20::ElementVector force;
  hex20::ElementMatrix tangent;
  for (int e = 0; e < m_body.mesh().num_elements(); ++e) {
    element_terms(e, full_displacement, force, &tangent);
    if (scale != 1.0) tangent *= scale;
    m_body.assembler().add_element_matrix(e, tangent, target);
  }
}

void NonlinearElasticity::add_internal_force_and_tangent(const Eigen::VectorXd& full_displacement,
                                                         Eigen::VectorXd& free_force,
                                                         SparseMatrix& target, double scale) const {
  hex20::ElementVector force;
  hex20::ElementMatrix tangent;
  for (int e = 0; e < m_body.mesh().num_elements(); ++e) {
    element_terms(e, full_displacement, force, &tangent);
    m_body.assembler().add_element_vector(e, force, free_force);
    if (scale != 1.0) tangent *= scale;
    m_body.assembler().add_element_matrix(e, tangent, target);
  }
}

}  // namespace myofem::fem
