#pragma once
/// @file muscle_contact.hpp
/// Contact between deforming bodies (muscles): every body's FEM boundary
/// nodes and embedded surface vertices are kept out of every other body's
/// deformed volume by the colliders' penalty law (penalty_law.hpp) on the
/// signed distance to the other's deformed boundary (deformed_boundary.hpp),
/// sliding without friction.
///
/// A point x (a node, or a vertex x = sum_k N_k x_k over its host nodes)
/// within the margin of another body has the penalty energy E of
/// blended_penalty.hpp over the triangles near it: over a face, E = P(d)
/// and, with g = grad_y d for y = [x; p0; p1; p2] (point_triangle_distance.hpp),
/// the force p(d) g pushes x along the normal n and the corners back along
/// -w_i n; where the closest triangle changes, the force turns over a band
/// of width `blend` instead of jumping. With nbar the blended distance
/// gradient,
///   F_y = -dE/dy - c e(d) (nbar . y') nbar        (e: the law's engagement)
/// equal and opposite, with no moment. The tangents, exact in both bodies'
/// DOFs (the faces' nodes move too), are
///   K_y = d^2E/dy^2 (symmetric),   D_y = c e(d) nbar nbar^T
/// (the damping force's change with position left out, as for the
/// colliders), carried to the nodes through x = sum N_k x_k.
///
/// Broad phase: a point is tested only when it is within the margin of the
/// other's box (refitted each evaluation); a vertex group (EmbeddedPoints)
/// is skipped whole when the ball around it is provably out of reach, and
/// a vertex when its distance from the group's centre says so (a signed
/// distance is 1-Lipschitz: d(x) >= d(c) - |x - c|). Between evaluations
/// every point keeps a lower bound on its distance from each other body
/// (separation_bounds.hpp): a point that was far is not searched again until
/// the two may have come within reach. Cost: O(#faces) to refit, O(1) per
/// group of points out of reach, and O(log #faces) per point near another body.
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

#include "contact/blended_penalty.hpp"
#include "contact/contact_set.hpp"
#include "contact/deformed_boundary.hpp"
#include "contact/penalty_law.hpp"
#include "contact/separation_bounds.hpp"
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
  /// @param[in] blend eps, cm, the width over which the force turns where the
  ///   closest triangle changes (blended_penalty.hpp); < 0: a tenth of the
  ///   margin; 0: the closest triangle alone (the force may jump there)
  /// @throws std::invalid_argument when a body's boundary does not close (see DeformedBoundary)
  MuscleContact(std::vector<ContactBody> bodies, PenaltyLaw law, double damping = 0.0, double blend = -1.0);

  const std::vector<ContactBody>& bodies() const { return m_bodies; }
  const PenaltyLaw& law() const { return m_law; }
  double damping() const { return m_damping; }
  double blend() const { return m_blend; }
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
  /// The smallest signed distance of any point of one body to another at x,
  /// among the points nearer than `within` cm (negative: inside); +inf when none is.
  double closest_approach(const Eigen::VectorXd& x, double within) const;

 private:
  /// A point of body `body` in contact with body `target`: its host nodes
  /// (combined indices) and weights, and the hit on the target.
  struct Contact;
  /// One point's contact in local coordinates [x; the candidates' nodes].
  struct Local;
  void evaluate(const Contact& c, bool with_hessian, Local& out) const;
  /// Calls visit(const Contact&) for every point closer than `reach` to
  /// another body (or inside it), grouped: one batch after another.
  template <class Visit>
  void for_each_contact(const Eigen::VectorXd& x, double reach, Visit&& visit) const;
  void refit(const Eigen::VectorXd& x) const;

  std::vector<ContactBody> m_bodies;
  PenaltyLaw m_law;
  double m_damping = 0.0;
  double m_blend = 0.0;
  int m_num_nodes = 0;
  std::vector<std::vector<int>> m_boundary_nodes;         // per body, its own indices
  std::vector<std::vector<std::vector<int>>> m_group_hosts;  // per body, per vertex group: combined host nodes
  mutable std::vector<DeformedBoundary> m_boundaries;     // per body, refitted to each x
  mutable std::vector<DeformedBoundary::Hit> m_hits;      // scratch: one point's candidates
  // per body, its point groups: one per boundary node, then its surfaces' groups
  mutable std::unique_ptr<SeparationBounds> m_bounds;
  mutable std::vector<PenaltyCandidate> m_candidates;     // scratch: the same in local coordinates
};

}  // namespace myofem::contact
