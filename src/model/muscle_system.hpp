#pragma once
/// @file muscle_system.hpp
/// The muscle's equations of motion on the free DOFs: linear elasticity,
/// Rayleigh damping, gravity and nodal loads, plus the fibers, tendons and
/// rigid-collider contact, each adding its force and tangents into shared
/// buffers.

#include <Eigen/Core>

#include <memory>
#include <optional>

#include "contact/contact_set.hpp"
#include "fem/elastic_body.hpp"
#include "fem/nonlinear_elasticity.hpp"
#include "muscle/activation.hpp"
#include "muscle/fiber_bundle.hpp"
#include "muscle/tendon.hpp"
#include "solve/linear_force_split.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::model {

/// The constant parts of the model, assembled once.
struct ElasticOperators {
  solve::SparseMatrix stiffness;           ///< K, dyne/cm
  solve::SparseMatrix mass;                ///< M, g
  solve::SparseMatrix damping;             ///< C = alpha M + beta K, dyne s/cm
  Eigen::VectorXd external_force;   ///< gravity + nodal loads, dyne
  /// beta, s: Rayleigh stiffness damping, applied to the elastic K in
  /// `damping` and to the current tangent stiffness of the fibers (which
  /// alone hold the muscle laterally when E is as soft as the paper's); not
  /// to the tendons, whose damping is their own (muscle/tendon.hpp).
  double stiffness_damping = 0.0;
  /// Large-deformation elasticity (corotational, neo-Hookean) replacing K u
  /// in the force and K in the tangent; null for the paper's linear model.
  /// Rayleigh damping keeps the reference K.
  std::shared_ptr<const fem::NonlinearElasticity> nonlinear;
};

/// @param[in] nodal_force full-length nodal loads, dyne
/// @param[in] mass_damping alpha, 1/s; @param[in] stiffness_damping beta, s
/// @param[in] lumped_mass HRZ-lumped (diagonal) mass instead of consistent;
///            the matrix keeps the consistent pattern (zeros off the diagonal)
///            so tangents of fibers and elements fit into it
ElasticOperators make_elastic_operators(const fem::ElasticBody& body, const Eigen::Vector3d& gravity,
                                        const Eigen::VectorXd& nodal_force, double mass_damping,
                                        double stiffness_damping, bool lumped_mass = false,
                                        std::optional<fem::NonlinearModel> nonlinear = std::nullopt);

/// Tangents are exact except for the change of the fibers'
/// stiffness-proportional damping with position (a term of order beta |v|,
/// left out as is usual for Rayleigh damping of nonlinear forces) and of the
/// tendons' viscous tension with length.
///
/// Its force splits (LinearForceSplit) into the constant loads, the
/// linear elastic K u (none for a large-deformation material, whose elastic
/// force is in the remainder), the Rayleigh C v, and the remainder: the
/// nodal forces of fibers, tendons and contact.
class MuscleSystem : public solve::SecondOrderSystem, public solve::LinearForceSplit {
 public:
  /// Keeps references to body and operators (they must outlive the system);
  /// owns its copies of fibers, tendons and activation.
  MuscleSystem(const fem::ElasticBody& body, const ElasticOperators& operators,
               std::optional<muscle::FiberBundle> fibers, muscle::TendonSet tendons,
               muscle::Activation activation);

  int size() const override { return m_body.dofs().num_free(); }
  const solve::SparseMatrix& mass() const override { return m_operators.mass; }
  void force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
             Eigen::VectorXd& force) const override;
  void tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const override;
  bool symmetric_tangents() const override;

  const solve::SparseMatrix& linear_stiffness() const override {
    return m_operators.nonlinear ? m_no_matrix : m_operators.stiffness;
  }
  const solve::SparseMatrix& linear_damping() const override { return m_operators.damping; }
  const Eigen::VectorXd& constant_force() const override { return m_operators.external_force; }
  void remainder_force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                       Eigen::VectorXd& force) const override;
  void remainder_tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                          solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const override;

  const fem::ElasticBody& body() const { return m_body; }
  const ElasticOperators& operators() const { return m_operators; }
  const std::optional<muscle::FiberBundle>& fibers() const { return m_fibers; }
  const muscle::TendonSet& tendons() const { return m_tendons; }
  muscle::TendonSet& tendons() { return m_tendons; }
  const muscle::Activation& activation() const { return m_activation; }

  /// Contact with rigid colliders (shared, immutable; null for none).
  void set_contact(std::shared_ptr<const contact::ContactSet> contact) { m_contact = std::move(contact); }
  const std::shared_ptr<const contact::ContactSet>& contact() const { return m_contact; }

  /// Current nodal positions X + u (full 3n, cm) for free displacements u.
  Eigen::VectorXd positions(const Eigen::VectorXd& displacement) const;
  /// Full-length vector of free values (zeros at fixed DOFs).
  Eigen::VectorXd full(const Eigen::VectorXd& free_values) const { return m_body.dofs().expand(free_values); }

  /// The world-space forces applied at the nodes (gravity, nodal loads,
  /// fibers and tendons; not the elastic or damping forces), full 3n, dyne.
  /// What the paper's arrows show.
  Eigen::VectorXd applied_forces(double time, const Eigen::VectorXd& displacement,
                                 const Eigen::VectorXd& velocity) const;

  /// Magnitude of the force the muscle exerts on tendon group `group`
  /// (elastic and viscous), dyne. @param[in] velocity free DOFs, cm/s
  double muscle_force(int group, double time, const Eigen::VectorXd& displacement,
                      const Eigen::VectorXd& velocity) const;

 private:
  /// Whether any force besides elasticity, damping and the constant loads acts.
  bool has_nodal_forces() const {
    return m_fibers || m_tendons.num_tendons() > 0 || (m_contact && !m_contact->empty());
  }
  /// m_x = X + u and m_v = v on all nodes (fixed DOFs at rest).
  void load_nodal_state(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity) const;
  /// force += the nodal forces (fibers, tendons, contact) on the free DOFs.
  void add_nodal_forces(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                        Eigen::VectorXd& force) const;
  /// The nodal forces' tangents added into stiffness and damping (their patterns must hold them, or insert).
  void add_nodal_tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                          solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const;

  const fem::ElasticBody& m_body;
  const ElasticOperators& m_operators;
  std::optional<muscle::FiberBundle> m_fibers;
  muscle::TendonSet m_tendons;
  muscle::Activation m_activation;
  std::shared_ptr<const contact::ContactSet> m_contact;
  Eigen::VectorXd m_reference;  // full 3n reference positions
  mutable Eigen::VectorXd m_x, m_v, m_nodal;  // scratch, full length
  mutable Eigen::VectorXd m_elastic;          // scratch, free DOFs
  bool m_fused_elastic_damping = false;       // K and C share a pattern: K u + C v in one pass
  solve::SparseMatrix m_no_matrix;                  // n x n without entries: no linear elastic part
};

}  // namespace myofem::model
