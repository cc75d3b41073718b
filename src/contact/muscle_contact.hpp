#pragma once
/// @file muscle_contact.hpp
/// Contact between deforming bodies (muscles): every body's FEM boundary
/// nodes and embedded surface vertices are kept out of every other body's
/// deformed volume by the colliders' penalty law (penalty_law.hpp) on the
/// signed distance to the other's deformed boundary (deformed_boundary.hpp),
/// sliding without friction.
///
/// A point x (a node, or a vertex x = sum_k N_k x_k over its host nodes)
/// within the margin of triangle (p0, p1, p2) of another body, closest point
/// q = sum_i w_i p_i, outward normal n, gets with g = grad_y d,
/// y = [x; p0; p1; p2] (point_triangle_distance.hpp):
///   F_y = p(d) g - c e(d) (g . y') g        (e: the law's engagement)
/// so x is pushed along n and the corners back along -w_i n: equal and
/// opposite, with no moment. The tangents, exact in both bodies' DOFs
/// (the face's nodes move too), are
///   K_y = -dF/dy = -p'(d) g g^T - p(d) H,   D_y = -dF/dy' = c e(d) g g^T
/// (the damping force's change with position left out, as for the
/// colliders), carried to the nodes through x = sum N_k x_k.
///
/// Broad phase: a point is tested only when it is within the margin of the
/// other's box (refitted each evaluation); a vertex group (EmbeddedPoints)
/// is skipped whole when the ball around it is provably out of reach, and
/// a vertex when its distance from the group's centre says so (a signed
/// distance is 1-Lipschitz: d(x) >= d(c) - |x - c|). Cost: O(#faces) to
/// refit plus O(log #faces) per point near another body.
///
/// Bodies live in one combined node numbering (body b's nodes at
/// first_node + 0 .. #nodes - 1), that of the system that holds them all;
/// positions and velocities are combined full-length vectors, and tangent
/// blocks are written at combined node indices (their pattern must hold
/// them: coupled_node_pairs() lists the pairs a configuration needs).

#include <Eigen/Core>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "contact/contact_set.hpp"
#include "contact/deformed_boundary.hpp"
#include "contact/penalty_law.hpp"
#include "fem/boundary_faces.hpp"
#include "fem/nodal_block_writer.hpp"

namespace myofem::contact {

/// One body as contact sees it.
struct ContactBody {
  std::string name;
  int first_node = 0;                     ///< its first node in the combined numbering
  Eigen::VectorXd rest_positions;         ///< 3 #nodes reference positions, cm
  std::vector<fem::BoundaryFace> faces;   ///< fem::boundary_faces, the body's own node indices
  /// Embedded surfaces riding on the body (columns: the body's own nodes);
  /// their vertices are kept out of the other bodies besides its boundary nodes.
  std::vector<std::shared_ptr<const EmbeddedPoints>> surfaces;
};

class MuscleContact {
 public:
  /// @param[in] damping c, dyne s/cm, on the relative normal velocity
  /// @throws std::invalid_argument when a body's boundary does not close (see DeformedBoundary)
  MuscleContact(std::vector<ContactBody> bodies, PenaltyLaw law, double damping = 0.0);

  const std::vector<ContactBody>& bodies() const { return m_bodies; }
  const PenaltyLaw& law() const { return m_law; }
  double damping() const { return m_damping; }
  /// The combined number of nodes (the end of the last body's range).
  int num_nodes() const { return m_num_nodes; }

  /// force += the contact forces at the nodes.
  /// @param[in] x, v combined full positions (cm) and velocities (cm/s), 3 num_nodes()
  void add_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& force) const;
  /// stiffness += K blocks, damping += D blocks (see the file comment), at combined node indices.
  void add_tangents(const Eigen::VectorXd& x, fem::NodalBlockWriter& stiffness, fem::NodalBlockWriter& damping) const;

  /// The pairs of nodes of different bodies (combined indices, each pair
  /// once with the smaller first, sorted) that the tangents at x couple,
  /// and those a point reaching `slack` (cm) past the margin would: the
  /// off-diagonal pattern a Newton matrix needs.
  std::vector<std::pair<int, int>> coupled_node_pairs(const Eigen::VectorXd& x, double slack = 0.0) const;

  /// The deepest point of any body inside another at x, cm (0 when none is inside).
  double deepest_penetration(const Eigen::VectorXd& x) const;

 private:
  /// A point of body `body` in contact with body `target`: its host nodes
  /// (combined indices) and weights, and the hit on the target.
  struct Contact;
  /// Calls visit(const Contact&) for every point closer than `reach` to
  /// another body (or inside it), grouped: one batch after another.
  template <class Visit>
  void for_each_contact(const Eigen::VectorXd& x, double reach, Visit&& visit) const;
  void refit(const Eigen::VectorXd& x) const;

  std::vector<ContactBody> m_bodies;
  PenaltyLaw m_law;
  double m_damping = 0.0;
  int m_num_nodes = 0;
  std::vector<std::vector<int>> m_boundary_nodes;         // per body, its own indices
  std::vector<std::vector<std::vector<int>>> m_group_hosts;  // per body, per vertex group: combined host nodes
  mutable std::vector<DeformedBoundary> m_boundaries;     // per body, refitted to each x
};

}  // namespace myofem::contact
