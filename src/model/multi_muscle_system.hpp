#pragma once
/// @file multi_muscle_system.hpp
/// Several muscles integrated together as one system (the muscles of a
/// limb). Each muscle keeps its own equations (MuscleSystem: its mesh,
/// material, fibers, tendons, activation and colliders) on its own free
/// DOFs; the state is [u_1; ...; u_m], with a dynamic [joint] the joint
/// angle q after them. Between the blocks act
///  - contact between the muscles (contact::MuscleContact on their nodes in
///    one combined numbering: muscle i's nodes from node_offset(i)), and
///  - a hinged body driven by several muscles' insertion tendons, each
///    muscle's to its own insertion on the body.
/// The mass matrix is block-diagonal (the muscles' M, the joint's inertia);
/// the tangents add the contact and joint couplings between the blocks, so
/// CVODE's reduced Newton solver factorises M + gamma D + gamma^2 K of all of
/// them as one matrix. Contact couples node pairs that change as the muscles
/// slide: tangents() grows the pattern (solve::BlockDiagonalPattern) when it
/// meets pairs it does not hold, as SecondOrderSystem::mass() allows, with
/// `pattern_slack` cm of foresight so that it seldom has to.
///
/// An insertion tendon from node x to the body point p(theta) has the energy
/// W(l), l = |p - x| (muscle::tendon_segment): force T e on the node,
/// generalized force -T e . p' on the joint, and the symmetric Hessian
///   K_xx = H, K_xq = -H p', K_qq = p'^T H p' + T e . p''.
/// The insertion tendons' damping is their own, as JointedMuscleSystem's for
/// one muscle (the tissue's Rayleigh beta does not act on them): the
/// Kelvin-Voigt law of muscle/tendon.hpp on the rate of their length,
/// dl/dt = g . (v_node, theta'), g = (-e, e . p'), which adds
/// (dT/dl') g g^T to the damping tangent.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "contact/muscle_contact.hpp"
#include "fem/dof_map.hpp"
#include "model/muscle_system.hpp"
#include "muscle/tendon_segment.hpp"
#include "rigid/hinged_body.hpp"
#include "solve/block_diagonal_pattern.hpp"

namespace myofem::model {

/// One muscle's tendons to the jointed body.
struct MuscleInsertion {
  int muscle = 0;                       ///< which muscle
  Eigen::Vector3d insertion = Eigen::Vector3d::Zero();  ///< on the body at the rest angle, cm
  std::vector<int> nodes;               ///< the muscle's own node indices
  std::vector<double> rest_lengths;     ///< cm (> 0)
  std::vector<double> max_forces;       ///< F0_t of each, dyne
  double damping_ratio = 0.0;           ///< zeta of each node on its tendon (muscle/tendon.hpp)
  std::vector<double> node_masses;      ///< of each tendon's node, g (empty: no damping)
};

/// A hinged body that several muscles drive.
struct SharedJoint {
  rigid::HingedBody body;               ///< its own insertion and applied force unused here
  std::vector<MuscleInsertion> insertions;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< cm/s^2, on the body
  double initial_angle = 0.0;           ///< theta at q = 0, rad
};

class MultiMuscleSystem : public solve::SecondOrderSystem {
 public:
  /// @param[in] muscles moved in; each refers to its model's body and operators, which must outlive this
  /// @param[in] contact between the muscles (null for none), its bodies in the muscles' order and node offsets
  /// @param[in] joint a dynamic joint the muscles drive, or none
  /// @param[in] pattern_slack cm: contact pairs this much beyond the margin join the pattern early
  MultiMuscleSystem(std::vector<MuscleSystem> muscles, std::shared_ptr<const contact::MuscleContact> contact,
                    std::optional<SharedJoint> joint, double pattern_slack = 0.1);

  int size() const override { return m_layout.size(); }
  const solve::SparseMatrix& mass() const override { return m_mass; }
  void force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
             Eigen::VectorXd& force) const override;
  void tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const override;
  bool symmetric_tangents() const override;

  int num_muscles() const { return static_cast<int>(m_muscles.size()); }
  const MuscleSystem& muscle(int i) const { return m_muscles[i]; }
  /// Where muscle i's free DOFs start in the state.
  int dof_offset(int i) const { return m_layout.offset(i); }
  /// Where muscle i's nodes start in the combined numbering.
  int node_offset(int i) const { return m_node_offsets[i]; }
  int num_nodes() const { return m_node_offsets.back(); }
  const std::shared_ptr<const contact::MuscleContact>& contact() const { return m_contact; }
  const std::optional<SharedJoint>& joint() const { return m_joint; }
  /// The joint coordinate's index in the state (requires a joint).
  int joint_dof() const { return m_layout.offset(num_muscles()); }
  /// theta, rad, of a state (requires a joint).
  double angle(const Eigen::VectorXd& displacement) const;
  /// How many times contact has grown the pattern.
  int pattern_revision() const { return m_layout.revision(); }

  /// Muscle i's part of a state (its free DOFs).
  Eigen::VectorXd part(int i, const Eigen::VectorXd& state) const {
    return state.segment(m_layout.offset(i), m_muscles[i].size());
  }
  /// Current positions X + u of every node, combined numbering (3 #nodes, cm).
  Eigen::VectorXd positions(const Eigen::VectorXd& displacement) const;
  /// Velocities of every node (zero at fixed DOFs), combined numbering.
  Eigen::VectorXd nodal_velocities(const Eigen::VectorXd& velocity) const;

  /// The contact forces between the muscles at every node (3 #nodes, dyne; zero without contact).
  Eigen::VectorXd contact_forces(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity) const;
  /// The deepest point of any muscle inside another, cm.
  double deepest_penetration(const Eigen::VectorXd& displacement) const;
  /// The applied nodal forces (each muscle's, plus insertion tendons and contact), 3 #nodes, dyne.
  Eigen::VectorXd applied_forces(double time, const Eigen::VectorXd& displacement,
                                 const Eigen::VectorXd& velocity) const;
  /// The summed tension of muscle i's insertion tendons, dyne (0 without).
  double insertion_force(int i, const Eigen::VectorXd& displacement) const;

  /// force += what couples the muscles: the contact between them, and the
  /// joint's (its coordinate's entry set: its body, gravity, the insertion
  /// tendons). With each muscle's own force this is force() (MultiMuscleSplit's remainder).
  void add_coupling_forces(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                           Eigen::VectorXd& force) const;
  /// stiffness, damping += the couplings' tangents (-d/du, -d/dv of the above),
  /// inserting the entries the matrices lack.
  void add_coupling_tangents(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                             solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const;

 private:
  /// Insertion tendon k of insertion j: its free DOFs in the state (-1 fixed).
  struct TendonDofs {
    std::array<int, 3> dofs;
  };
  /// One insertion tendon at a state: its segment (the tension elastic plus
  /// viscous), the DOFs it acts on, its 4 x 4 stiffness tangent in
  /// (x_node, theta) and its damping tangent (dT/dl') g g^T.
  struct InsertionTendon {
    muscle::TendonSegment segment;
    int node;                    ///< combined numbering
    Eigen::Vector3d point_rate;  ///< d(insertion point)/d(theta)
    const TendonDofs& dofs;
    Eigen::Matrix4d hessian;
    Eigen::Matrix4d damping;
  };
  /// Calls visit(tendon) for every insertion tendon at positions x, the angle and the velocities.
  template <class Visit>
  void for_each_insertion_tendon(const Eigen::VectorXd& x, double angle, const Eigen::VectorXd& velocity,
                                 Visit visit) const;
  void add_joint_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                        Eigen::VectorXd& force) const;
  void add_joint_tangents(const Eigen::VectorXd& x, double angle, const Eigen::VectorXd& velocity,
                          solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const;
  /// The contact's and the joint's tangents at positions x.
  void add_coupling_tangents(const Eigen::VectorXd& x, const Eigen::VectorXd& displacement,
                             const Eigen::VectorXd& velocity, solve::SparseMatrix& stiffness,
                             solve::SparseMatrix& damping) const;
  /// Grows the pattern to hold the contact pairs at x; refills the mass when it did.
  void cover_contact_pairs(const Eigen::VectorXd& x) const;
  void fill_mass() const;

  std::vector<MuscleSystem> m_muscles;
  std::shared_ptr<const contact::MuscleContact> m_contact;
  std::optional<SharedJoint> m_joint;
  double m_pattern_slack;
  std::vector<int> m_node_offsets;           // num_muscles + 1
  std::unique_ptr<fem::DofMap> m_dofs;       // combined nodes' free DOFs (= the state's muscle part)
  std::vector<std::vector<TendonDofs>> m_tendon_dofs;  // per insertion, per tendon
  solve::SparseMatrix m_joint_block;         // 1 x 1 inertia
  mutable solve::BlockDiagonalPattern m_layout;
  mutable solve::SparseMatrix m_mass;
  mutable std::vector<solve::SparseMatrix> m_block_stiffness, m_block_damping;  // scratch, per muscle
  mutable std::vector<Eigen::VectorXd> m_part_u, m_part_v, m_part_f;           // scratch, per muscle
  mutable Eigen::VectorXd m_contact_force;                                      // scratch, 3 #nodes
};

}  // namespace myofem::model
