#pragma once
/// @file nonlinear_elasticity.hpp
/// Global internal force and tangent of a large-deformation elastic body
/// (corotational linear or neo-Hookean 20-node bricks), assembled on the free
/// DOFs with the body's fixed sparsity pattern. A force contributor in the
/// sense of STYLE rule 7: it adds into the caller's buffers.

#include <Eigen/Core>

#include <vector>

#include "fem/elastic_body.hpp"
#include "fem/hyperelastic.hpp"
#include "fem/nonlinear_element.hpp"
#include "fem/sparse_assembler.hpp"

namespace myofem::fem {

/// The large-deformation material models (DESIGN.md, "Nonlinear materials").
enum class NonlinearModel {
  corotational,  ///< linear Hooke in a per-element corotated frame
  neo_hookean,   ///< CalculiX/Abaqus NEO HOOKE, C10 = mu/2, D1 = 2/kappa
};

class NonlinearElasticity {
 public:
  using Model = NonlinearModel;

  /// Precomputes the per-element constants (K0 and centre gradients for the
  /// corotational model; C10 and D1 for neo-Hookean) from the body's E and nu.
  /// @param[in] body keeps a reference: the body must outlive this object
  NonlinearElasticity(const ElasticBody& body, Model model);

  Model model() const { return m_model; }
  /// Whether add_tangent keeps a symmetric matrix symmetric: true for
  /// neo-Hookean; false for the corotational consistent tangent.
  bool symmetric_tangent() const { return m_model == Model::neo_hookean; }

  /// f_int(u) on the free DOFs, dyne (resized and overwritten).
  /// @param[in] full_displacement 3n, cm; fixed entries are the prescribed
  ///   displacements (need not be zero)
  /// @param[out] free_force #free
  /// @throws SolverError "element <id> inverted (J = ...)" when det F <= 0 at a point
  void internal_force(const Eigen::VectorXd& full_displacement, Eigen::VectorXd& free_force) const;

  /// free_force += f_int(u), dyne. @param[in,out] free_force #free
  void add_internal_force(const Eigen::VectorXd& full_displacement, Eigen::VectorXd& free_force) const;

  /// target += scale * df_int/du on the free DOFs, dyne/cm.
  /// @param[in,out] target a matrix from body.assembler().zero_matrix() (values added)
  /// @throws SolverError for an inverted element
  void add_tangent(const Eigen::VectorXd& full_displacement, SparseMatrix& target,
                   double scale = 1.0) const;

  /// Element e alone (cubature evaluates a few): its internal force (60,
  /// node-major) and, when tangent is not null, df/du, at its nodes'
  /// displacements. @throws SolverError when it is inverted
  void element_force_and_tangent(int element, const hex20::NodeCoords& displacement, hex20::ElementVector& force,
                                 hex20::ElementMatrix* tangent) const;

  /// Both in one pass over the elements (one kinematics evaluation per point).
  void add_internal_force_and_tangent(const Eigen::VectorXd& full_displacement,
                                      Eigen::VectorXd& free_force, SparseMatrix& target,
                                      double scale = 1.0) const;

 private:
  /// Element e's force and (when tangent is not null) tangent; throws when inverted.
  void element_terms(int element, const Eigen::VectorXd& full_displacement,
                     hex20::ElementVector& force, hex20::ElementMatrix* tangent) const;

  const ElasticBody& m_body;
  Model m_model;
  NeoHookean m_law;
  std::vector<CorotationalElement> m_corotational;  // #elements, corotational model only
};

}  // namespace myofem::fem
