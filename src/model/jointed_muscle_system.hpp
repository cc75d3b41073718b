#pragma once
/// @file jointed_muscle_system.hpp
/// The muscle pulling a rigid body on a hinge (the biceps and the forearm,
/// coupling = "dynamic"): the muscle's free DOFs u (n) plus one rigid
/// generalized coordinate, the joint angle, integrated together by CVODE.
/// State: [u; q], q = theta - theta_initial (rad), so the integration starts
/// from zero; velocities [v; theta_dot].
///
/// Each insertion tendon ties a muscle node x to the body's insertion point
/// p(theta) with the energy W(l), l = |p - x|, dW/dl = T = F0_t f_T(strain):
/// force on the node T e (e = (p - x) / l), generalized force on the joint
/// -T e . p'. Its tangent, the Hessian of W in (x, theta), is symmetric:
/// \f[ K_{xx} = H, \quad K_{x\theta} = -H p', \quad K_{\theta\theta} = p'^T H p' + T e \cdot p'', \f]
/// \f$ H = T' e e^T + (T / l)(I - e e^T) \f$. The mass matrix is M with the
/// joint's inertia appended on the diagonal; its pattern holds the coupling
/// entries (row and column n at the insertion nodes' DOFs) so CVODE's reduced
/// Newton solver factors the coupled system M + gamma D + gamma^2 K as one.
/// Rayleigh stiffness damping (beta) acts on the insertion tendons as on the
/// muscle's other tendons, with their full coupled tangent.

#include <Eigen/Core>

#include <array>
#include <vector>

#include "model/muscle_system.hpp"
#include "rigid/hinged_body.hpp"

namespace myofem::model {

/// Tendons from muscle nodes to the hinged body's insertion point.
/// Their damping is their own, as a [[tendon]]'s (muscle/tendon.hpp):
/// Kelvin-Voigt on the rate of their length, with the insertion's motion.
struct InsertionTendons {
  std::vector<int> nodes;            ///< node indices
  std::vector<double> rest_lengths;  ///< slack lengths, cm (> 0)
  std::vector<double> max_forces;    ///< F0_t of each, dyne
  double damping_ratio = 0.0;        ///< zeta of each node on its tendon
  std::vector<double> node_masses;   ///< g (empty: no damping)
};

class JointedMuscleSystem : public solve::SecondOrderSystem {
 public:
  /// @param[in] muscle the muscle's equations (moved in; it refers to the
  ///            model's body and operators, which must outlive this)
  /// @param[in] body the hinged rigid body; its insertion is the tendons' end
  /// @param[in] gravity cm/s^2 (acts on the rigid body; the muscle has its own)
  /// @param[in] initial_angle theta at q = 0, rad
  JointedMuscleSystem(MuscleSystem muscle, rigid::HingedBody body, InsertionTendons tendons,
                      const Eigen::Vector3d& gravity, double initial_angle);

  int size() const override { return m_num_muscle + 1; }
  const solve::SparseMatrix& mass() const override { return m_mass; }
  void force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
             Eigen::VectorXd& force) const override;
  void tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const override;
  bool symmetric_tangents() const override { return m_muscle.symmetric_tangents(); }

  const MuscleSystem& muscle() const { return m_muscle; }
  const rigid::HingedBody& body() const { return m_body; }
  /// Number of the muscle's free DOFs n (the joint coordinate is entry n).
  int num_muscle_dofs() const { return m_num_muscle; }
  /// theta, rad, of a state.
  double angle(const Eigen::VectorXd& displacement) const { return m_initial_angle + displacement[m_num_muscle]; }
  /// Sum of the insertion tendons' tensions, dyne.
  double insertion_force(const Eigen::VectorXd& displacement) const;
  /// The muscle's applied nodal forces plus the insertion tendons' pull, full 3n, dyne.
  Eigen::VectorXd applied_forces(double time, const Eigen::VectorXd& displacement,
                                 const Eigen::VectorXd& velocity) const;

 private:
  struct TendonState {
    Eigen::Vector3d direction;  // e, node toward insertion
    double tension;             // T, dyne (elastic and viscous)
    Eigen::Matrix3d hessian;    // H, dyne/cm
    double damping = 0.0;       // dT/dl', dyne s/cm
  };
  /// Tendon i's state; with `rate` (dl/dt, cm/s) its viscous part too.
  TendonState tendon_state(int i, const Eigen::Vector3d& node, const Eigen::Vector3d& insertion,
                           const double* rate = nullptr) const;
  /// dl/dt of tendon i along e: the insertion's velocity less the node's.
  double tendon_rate(int i, const Eigen::Vector3d& direction, const Eigen::VectorXd& velocity,
                     const Eigen::Vector3d& point_rate) const;
  /// The 4 x 4 Hessian of one tendon's energy in (x_node, theta).
  Eigen::Matrix4d tendon_tangent(const TendonState& s, const Eigen::Vector3d& rate,
                                 const Eigen::Vector3d& curvature) const;
  /// stiffness += the tendons' tangents, damping += their viscous part's, in the augmented pattern.
  void add_tendon_tangents(const Eigen::VectorXd& x, double angle, const Eigen::VectorXd& velocity,
                           solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const;
  /// Copies a muscle-pattern matrix into the augmented pattern (row and column n zero).
  void embed_muscle_matrix(const solve::SparseMatrix& muscle, solve::SparseMatrix& target) const;
  /// Nodal positions X + u (full 3n) from the augmented state.
  Eigen::VectorXd node_positions(const Eigen::VectorXd& displacement) const;

  MuscleSystem m_muscle;
  rigid::HingedBody m_body;
  InsertionTendons m_tendons;
  Eigen::Vector3d m_gravity;
  double m_initial_angle;
  int m_num_muscle;
  std::vector<std::array<int, 3>> m_tendon_dofs;  // free DOF of each tendon node's components, -1 when fixed
  solve::SparseMatrix m_mass;
  mutable solve::SparseMatrix m_muscle_stiffness, m_muscle_damping;  // scratch, muscle pattern
  mutable Eigen::VectorXd m_head, m_head_velocity, m_head_force;  // scratch, n
};

}  // namespace myofem::model
