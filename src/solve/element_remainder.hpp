#pragma once
/// @file element_remainder.hpp
/// A LinearForceSplit's remainder g(t, u, v) written as a sum over elements,
/// each of which reads and loads only its own few DOFs:
/// \f[ g = \sum_e L_e^T g_e(t, L_e u, L_e v), \f]
/// L_e the element's DOF gather. This is what an element cubature of the
/// projected remainder needs (solve/reduced_cubature.hpp): the projection
/// \f$ \Phi^T g \f$ is \f$ \sum_e \Phi_e^T g_e \f$ with \f$ \Phi_e = L_e \Phi \f$,
/// and a weighted subset of the elements stands for the sum. Elements that
/// must stay exact (few, and not alike: a tendon on one node) are flagged
/// so: they keep weight 1 and are always evaluated.

#include <Eigen/Core>

#include <vector>

namespace myofem::solve {

class ElementRemainder {
 public:
  virtual ~ElementRemainder() = default;

  virtual int num_elements() const = 0;
  /// Element e's DOFs in the system's free numbering; -1 for a fixed DOF
  /// (zero displacement and velocity, its force discarded).
  virtual const std::vector<int>& element_dofs(int e) const = 0;
  /// Whether element e stays exact (weight 1, never fitted away).
  virtual bool exact(int e) const = 0;
  /// g_e(t, u_e, v_e), dyne, written into force (resized to element_dofs(e)).
  virtual void element_force(int e, double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                             Eigen::VectorXd& force) const = 0;
  /// -dg_e/du_e and -dg_e/dv_e, dense (resized).
  virtual void element_tangents(int e, double time, const Eigen::VectorXd& displacement,
                                const Eigen::VectorXd& velocity, Eigen::MatrixXd& stiffness,
                                Eigen::MatrixXd& damping) const = 0;
};

}  // namespace myofem::solve
