#pragma once
/// @file contact_set.hpp
/// The rigid colliders of a scene and the points that must stay out of
/// them: FEM nodes, and vertices of embedded surfaces (x_v = sum_i N_i x_i
/// over the host element's nodes). Each point inside a collider's margin
/// gets the penalty force p(d) grad d (plus damping -c w(d) (n . v) n);
/// a vertex's force goes to its host nodes as N_i f, its Jacobian as
/// N_i N_j df/dx.
///
/// Tangents (stiffness = -df/dx, damping = -df/dv):
///   K = -p'(d) n n^T - p(d) H,   H = Hessian of d (the normal's change:
///       curvature of the collider; zero for planes and mesh faces)
///   D = c w(d) n n^T
/// The damping force's change with position (order c |v| / radius) is left
/// out, as for Rayleigh damping of the fibers.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <string>
#include <vector>

#include "contact/penalty_law.hpp"
#include "contact/signed_distance.hpp"
#include "fem/nodal_block_writer.hpp"

namespace myofem::contact {

/// Surface vertices riding on the FEM mesh: row v of `interpolation` holds
/// N_i(xi_v) at the columns of its host element's nodes (#vertices x #nodes).
///
/// Broad phase: the vertices are grouped by host nodes; a group's vertices lie
/// within spread * max_i |x_i - c| of the centre c of its nodes (|x_v - c| =
/// |sum N_i (x_i - c)| <= sum |N_i| max |x_i - c|), and a signed distance is
/// 1-Lipschitz, so a group whose centre is farther than margin + that radius
/// from a collider is skipped without touching its vertices.
struct EmbeddedPoints {
  using Weights = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  struct Group {
    std::vector<int> nodes;     ///< the host nodes (the columns of its rows)
    std::vector<int> vertices;  ///< rows of `interpolation`
    double spread = 1.0;        ///< max over its vertices of sum |N_i|
  };
  std::string name;
  Weights interpolation;
  std::vector<Group> groups;

  /// Groups the rows of `interpolation` by their columns.
  static EmbeddedPoints from_interpolation(std::string name, Weights interpolation);
};

struct Collider {
  std::string name;
  std::shared_ptr<const SignedDistance> distance;
  PenaltyLaw law;
  double damping = 0.0;  ///< c, dyne s/cm
  std::vector<int> nodes;  ///< FEM node indices that collide
  std::vector<std::shared_ptr<const EmbeddedPoints>> surfaces;
};

/// The deepest penetration of one collider, cm (0 when nothing is inside).
struct Penetration {
  double nodes = 0.0;
  double vertices = 0.0;
  double closest_distance = 1e300;  ///< smallest signed distance of any point, cm
};

class ContactSet {
 public:
  explicit ContactSet(std::vector<Collider> colliders);

  const std::vector<Collider>& colliders() const { return m_colliders; }
  bool empty() const { return m_colliders.empty(); }

  /// force += contact forces at the nodes. @param[in] x, v full 3n positions (cm) and velocities (cm/s)
  void add_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& force) const;
  /// stiffness += K blocks, damping += D blocks (see the file comment).
  void add_tangents(const Eigen::VectorXd& x, fem::NodalBlockWriter& stiffness,
                    fem::NodalBlockWriter& damping) const;

  /// Per collider, how deep its points are inside it at positions x.
  std::vector<Penetration> penetrations(const Eigen::VectorXd& x) const;

 private:
  std::vector<Collider> m_colliders;
};

}  // namespace myofem::contact
