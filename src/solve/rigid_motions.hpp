#pragma once
/// @file rigid_motions.hpp
/// Which rigid-body motions of a body nothing resists. A part of a mesh
/// (elements connected through shared nodes) moves rigidly by
///   delta(x) = t + theta x (x - c) / L,   q = (t, theta) in R^6,
/// c its nodes' centroid and L their rms distance from it, so both halves
/// of q are displacements (cm) of one size. A restraint resists the
/// displacement of one point x along a unit direction n: it sees the motion
/// as n . delta(x) = [n; r x n] . q with r = (x - c) / L. The motions no
/// restraint sees are the null space of the 6 x 6 Gram matrix
///   G = sum over the part's restraints of [n; r x n] [n; r x n]^T,
/// taken relative to G's largest eigenvalue, which makes the test
/// independent of the mesh's units, its size and the number of restraints.
/// An elastic body's stiffness vanishes on exactly these motions, so a
/// static solve of a body with one left is singular.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace myofem::solve {

/// One restraint: it resists the displacement of a point of a part along a direction.
struct PointRestraint {
  int part = 0;                                         ///< the part the point moves with
  Eigen::Vector3d point = Eigen::Vector3d::Zero();      ///< rest position, cm
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX(); ///< resisted direction (normalised when used)
};

/// The rigid motions of one part that no restraint resists.
struct FreeRigidMotions {
  int part = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< c, cm
  double length = 1.0;                                 ///< L, cm
  /// Orthonormal basis of the free motions, 6 x count: q = (t, theta), cm.
  Eigen::Matrix<double, 6, Eigen::Dynamic> basis;

  int count() const { return static_cast<int>(basis.cols()); }
  /// Displacement at x of free motion k, cm.
  Eigen::Vector3d displacement(int k, const Eigen::Vector3d& x) const;
};

/// A motion is free when G's eigenvalue on it is below this fraction of its
/// largest: a restraint 1e-5 times weaker in amplitude than the strongest,
/// e.g. points off a line by 1e-5 of the body's size. An exact line in
/// double precision lies 1e-16 off.
inline constexpr double free_motion_tolerance = 1e-10;

/// The parts with a free rigid motion, in part order.
/// @param[in] nodes #nodes x 3 rest positions, cm
/// @param[in] part_of_node part index of each node (-1: in no part, ignored)
/// @param[in] num_parts parts are 0 .. num_parts - 1
/// @param[in] restraints every restraint of every part
std::vector<FreeRigidMotions> unresisted_rigid_motions(
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
    const std::vector<int>& part_of_node, int num_parts, const std::vector<PointRestraint>& restraints);

/// How hard nodal forces push a part along its free motions: |B^T Q| over
/// sum_i |f_i| (1 + |r_i|), with Q = (sum f_i, sum r_i x f_i) the forces'
/// resultant and moment about c (moment / L); 0 when they balance along
/// every free motion (a body resting on a frictionless floor under gravity
/// normal to it), up to 1 when they act along one.
/// @param[in] forces full 3n nodal forces, dyne
double push_along_free_motions(
    const FreeRigidMotions& free,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
    const std::vector<int>& part_of_node, const Eigen::VectorXd& forces);

/// As many free DOFs as there are free motions, such that holding them at
/// zero holds every free motion: the first pivots of a column-pivoted QR of
/// the motions' displacements on the free DOFs (the best-conditioned
/// choice, greedily).
/// @param[in] free_to_full full DOF index (3 node + axis) of each free DOF
/// @return free DOF indices
std::vector<int> dofs_holding(
    const std::vector<FreeRigidMotions>& free,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
    const std::vector<int>& part_of_node, const std::vector<int>& free_to_full);

/// u less its least-squares fit by the free motions on each part's nodes:
/// the representative of a family of equilibria (a body that may slide)
/// that has not slid on average.
/// @param[in] free_to_full full DOF index of each free DOF
/// @param[in] displacement free DOFs, cm
Eigen::VectorXd without_free_motions(
    const std::vector<FreeRigidMotions>& free,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
    const std::vector<int>& part_of_node, const std::vector<int>& free_to_full, const Eigen::VectorXd& displacement);

/// The free motions in words along the world axes, e.g. "translation along
/// x, y, z and rotation about x, y, z", "rotation about z through (-0.5,
/// -0.5, 3)", "translation along x, y and rotation about z".
std::string describe_rigid_motions(const FreeRigidMotions& free);

}  // namespace myofem::solve
