#pragma once
/// @file fiber_bundle.hpp
/// The muscle's contractile fibers: Zajac/Hill force generators between node
/// pairs. Each fiber pulls its two nodes toward each other with
/// \f[ F = F_0^{fiber} \left(a f_L(\tilde l) f_V(\tilde v) + f_{PE}(\tilde l)\right) \cos\alpha \f]
/// along its current direction, where \f$\tilde l = l / l_0\f$ and
/// \f$\tilde v = d \cdot (v_b - v_a) / (l_0 V_{max})\f$ come from the state.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "fem/mesh.hpp"
#include "fem/nodal_block_writer.hpp"

namespace myofem::muscle {

/// One force generator.
struct Fiber {
  int node_a;          ///< node index
  int node_b;          ///< node index
  double rest_length;  ///< l0, its optimal length (its length in the rest mesh), cm
  double max_force;    ///< F0 of this fiber, dyne
};

/// How F0 is divided among the fibers (segments: element edge halves).
enum class ForceSplit {
  /// One F0 for each chain of segments in series (series_chains), since
  /// fibers in series carry one tension: the chain's mean served
  /// cross-section (its served volume / its rest length), scaled so that the
  /// chains' axial force summed over a cut across the muscle is F0 (see
  /// make_edge_fibers). On a prismatic mesh the same as cross_section.
  series,
  /// Each segment by the cross-section it serves locally (served volume /
  /// rest length): segments in series differ where the cross-section varies,
  /// and on a tapered muscle the wide part overstretches the narrow one.
  cross_section,
  /// As in the paper: F0 / #fibers each, and half of it applied at each node.
  paper,
};

/// Constants shared by the fibers of one muscle.
struct FiberProperties {
  double max_shortening_velocity = 10.0;  ///< Vmax, fiber rest lengths per second
  double pennation = 0.0;                 ///< alpha, rad
  bool force_velocity = true;             ///< false: f_V = 1 (the paper's oscillating variant)
  double applied_fraction = 1.0;          ///< 0.5 with the paper's split
};

/// Fibers along the element edges of natural direction `direction` (0 = xi,
/// 1 = eta, 2 = zeta) of the given elements, each edge split at its mid-node
/// (8 per brick). An edge shared by several elements (in either orientation)
/// is one fiber serving all their cross-sections.
///
/// The series split: with the muscle's line of action e (the mean fiber
/// direction), its extent H along e and PCSA = volume / fiber_length, chain
/// c of mean served cross-section A_c = (its served volume) / (its rest
/// length) gets
///   F0_c = F0 (fiber_length / H) A_c / S,
/// S = the mean over cuts normal to e of sum_{chains cut} A_c cos(theta),
/// theta a segment's angle to e, over the cuts that every connected fiber
/// network crosses. Where the chains run from end to end as straight lines
/// (a box, a linearly tapered box) every cut then sums F0_c cos(theta) to
/// exactly F0 (fiber_length / H), F0 by default; where they bend or branch,
/// the mean over the cuts does. Prismatic: F0_c = F0 A_c / PCSA, the
/// cross_section split.
/// @param[in] max_isometric_force the muscle's F0, dyne
/// @param[in] fiber_length the muscle's optimal fiber length, cm, for the
///            cross-section splits (PCSA = volume / fiber_length); <= 0 takes
///            the mesh's extent along the mean fiber direction
/// @throws std::invalid_argument for a segment of no length or no volume
std::vector<Fiber> make_edge_fibers(const fem::Mesh& mesh, const std::vector<int>& elements, int direction,
                                    double max_isometric_force, ForceSplit split, double fiber_length);
/// The same with each element's own natural direction (`directions[i]` for
/// `elements[i]`), as natural_directions_along chooses them.
std::vector<Fiber> make_edge_fibers(const fem::Mesh& mesh, const std::vector<int>& elements,
                                    const std::vector<int>& directions, double max_isometric_force, ForceSplit split,
                                    double fiber_length);

/// For each element, the natural direction (0 xi, 1 eta, 2 zeta) whose four
/// edges run closest to the world direction `axis` (the largest mean
/// |cos|; ties to the lower index): fibers along one line of action on a
/// mesh whose elements are numbered in any orientation.
std::vector<int> natural_directions_along(const fem::Mesh& mesh, const std::vector<int>& elements,
                                          const Eigen::Vector3d& axis);

/// The state of one fiber.
struct FiberState {
  double length_norm;    ///< l / l0
  double velocity_norm;  ///< dl/dt / (l0 Vmax), negative when shortening
  double tension;        ///< F, dyne (before applied_fraction)
};

class FiberBundle {
 public:
  FiberBundle(std::vector<Fiber> fibers, const FiberProperties& properties);

  const std::vector<Fiber>& fibers() const { return m_fibers; }
  const FiberProperties& properties() const { return m_properties; }
  int num_fibers() const { return static_cast<int>(m_fibers.size()); }

  /// State of fiber i at positions x and velocities v (full 3n vectors, cm, cm/s).
  FiberState state(int i, const Eigen::VectorXd& x, const Eigen::VectorXd& v, double activation) const;

  /// force += the fibers' nodal forces (full 3n, dyne).
  void add_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double activation,
                  Eigen::VectorXd& force) const;

  /// stiffness += -d(force)/dx and damping += -d(force)/dv. The stiffness is
  /// not symmetric while fibers move (f_V makes the tension depend on the
  /// direction through the velocity); damping is symmetric.
  void add_tangents(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double activation,
                    fem::NodalBlockWriter& stiffness, fem::NodalBlockWriter& damping) const;

  /// Stiffness-proportional damping of the fibers: force -= beta K_f v, with
  /// K_f their tangent stiffness at rest velocity (axial and geometric, so it
  /// also damps the lateral, string-like modes that the tension gives them).
  void add_stiffness_damping(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double activation, double beta,
                             Eigen::VectorXd& force) const;
  /// writer += K_f at rest velocity (the damping tangent, scaled by the writer).
  void add_rest_stiffness(const Eigen::VectorXd& x, double activation, fem::NodalBlockWriter& writer) const;

  /// Fiber i alone, as a two-node element (cubature evaluates a few): its
  /// force on node a (node b takes the opposite), at a's and b's positions
  /// and velocities, with the stiffness-proportional damping when beta > 0;
  /// the sum of add_forces and add_stiffness_damping for this fiber.
  Eigen::Vector3d pull(int i, const Eigen::Vector3d& x_a, const Eigen::Vector3d& x_b, const Eigen::Vector3d& v_a,
                       const Eigen::Vector3d& v_b, double activation, double beta) const;
  /// Its tangents as G blocks of the pair [[G, -G], [-G, G]]: stiffness as
  /// add_tangents adds it, damping as add_tangents and beta times
  /// add_rest_stiffness add it.
  void pair_tangents(int i, const Eigen::Vector3d& x_a, const Eigen::Vector3d& x_b, const Eigen::Vector3d& v_a,
                     const Eigen::Vector3d& v_b, double activation, double beta, Eigen::Matrix3d& stiffness,
                     Eigen::Matrix3d& damping) const;

  /// Mean of l / l0 over the fibers.
  double mean_length_norm(const Eigen::VectorXd& x) const;

 private:
  std::vector<Fiber> m_fibers;
  FiberProperties m_properties;
};

}  // namespace myofem::muscle
