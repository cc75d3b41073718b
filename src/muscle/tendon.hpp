#pragma once
/// @file tendon.hpp
/// Tendons: each one ties a mesh node to a world point (bone, clamp) and pulls
/// along their joining line with a Kelvin-Voigt tension, elastic plus viscous,
///   T = F0_t f_T(strain) + c dl/dt,   c = 2 zeta sqrt(k m),
/// k = F0_t f_T'(strain) / l_s the tendon's stiffness at its strain, m the
/// mass of its node (HRZ-lumped) and zeta its damping ratio: zeta of the
/// node oscillating on its tendon, the stiff local mode (kHz for the frog)
/// that a tendon on one node of a mesh brings. dl/dt is the rate of the
/// tendon's own length, from the node's and the anchor's velocities, so a
/// moving anchor is not resisted by the damper, only a stretching tendon.
/// A tendon cannot push: where shortening fast would make T negative, the
/// viscous part is smoothly limited, T = F_e exp(c l' / F_e) for c l' < 0
/// (C1 at c l' = 0); slack (zero force, no damping) when shorter than its
/// rest length. A group's anchors may move on a prescribed schedule, and it
/// may pay out slack (a rope let out: the quick release's stop).

#include <Eigen/Core>

#include <string>
#include <vector>

#include "fem/nodal_block_writer.hpp"
#include "muscle/activation.hpp"

namespace myofem::muscle {

/// The scenes' default tendon damping ratio zeta (see the file comment).
inline constexpr double default_tendon_damping_ratio = 1.0;

/// A prescribed piecewise-linear anchor displacement, cm, against time.
struct AnchorMotion {
  PiecewiseLinear dx, dy, dz;
  Eigen::Vector3d operator()(double time) const { return {dx(time), dy(time), dz(time)}; }
};

/// A tendon's Kelvin-Voigt tension and its derivatives (the law above).
struct ViscoelasticTension {
  double tension = 0.0;    ///< T >= 0, dyne
  double stiffness = 0.0;  ///< dT/dl at a fixed rate dl/dt, dyne/cm
  double damping = 0.0;    ///< dT/dl', dyne s/cm
};

/// @param[in] elastic F0_t f_T, dyne; @param[in] stiffness its dT/dl, dyne/cm
/// @param[in] stiffness_slope d^2 (F0_t f_T) / dl^2, dyne/cm^2 (c's change with l)
/// @param[in] rate dl/dt of the tendon, cm/s
/// @param[in] damping_ratio zeta; @param[in] node_mass m, g
ViscoelasticTension viscoelastic_tension(double elastic, double stiffness, double stiffness_slope, double rate,
                                         double damping_ratio, double node_mass);

/// Slack let out between two times along a smoothstep, x^2 (3 - 2x): its
/// rate starts and ends at zero, so a viscous tendon's force does not jump
/// (a jump in force is a jump in acceleration, which no error-controlled
/// step can straddle).
struct SlackPayout {
  double start = 0.0;     ///< s
  double duration = 0.0;  ///< s (> 0 when amount != 0)
  double amount = 0.0;    ///< cm, let out by start + duration
  double operator()(double time) const;
  /// d/dt, cm/s.
  double rate(double time) const;
};

/// The tendons of one attachment (e.g. all those to the bone).
struct TendonGroup {
  std::string name;
  std::vector<int> nodes;                ///< node index of each tendon
  std::vector<Eigen::Vector3d> anchors;  ///< world point of each tendon at t = 0, cm
  std::vector<double> rest_lengths;      ///< slack length of each tendon, cm (> 0)
  std::vector<double> max_forces;        ///< F0_t of each tendon, dyne
  AnchorMotion motion;                   ///< displacement of all anchors
  Eigen::Vector3d extra_offset = Eigen::Vector3d::Zero();  ///< a static shift (experiments), cm
  /// Slack let out over time, cm: each tendon's length counts less by it
  /// (its stiffness is unchanged), so the node may move that much farther
  /// from the anchor before the tendon pulls.
  SlackPayout payout;
  double damping_ratio = 0.0;            ///< zeta, of the node on its tendon
  std::vector<double> node_masses;       ///< m of each tendon's node, g (empty: no damping)

  int size() const { return static_cast<int>(nodes.size()); }
  Eigen::Vector3d anchor(int i, double time) const { return anchors[i] + motion(time) + extra_offset; }
  /// d/dt of anchor(i, time), cm/s.
  Eigen::Vector3d anchor_velocity(double time) const {
    return {motion.dx.slope(time), motion.dy.slope(time), motion.dz.slope(time)};
  }
};

class TendonSet {
 public:
  TendonSet() = default;
  explicit TendonSet(std::vector<TendonGroup> groups) : m_groups(std::move(groups)) {}

  const std::vector<TendonGroup>& groups() const { return m_groups; }
  std::vector<TendonGroup>& groups() { return m_groups; }
  int num_tendons() const;
  /// Whether some tendon is damped (then its position tangent is not symmetric).
  bool damped() const;
  /// Index of the group called `name`, or -1.
  int find(const std::string& name) const;

  /// force += the tendons' pull on their nodes (full 3n, dyne), at positions
  /// x (cm) and velocities v (cm/s), full 3n.
  void add_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double time, Eigen::VectorXd& force) const;
  /// stiffness += -d(force)/dx (not symmetric where a damped tendon turns
  /// while it stretches), damping += -d(force)/dv (symmetric); exact.
  void add_tangents(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double time, fem::NodalBlockWriter& stiffness,
                    fem::NodalBlockWriter& damping) const;
  /// Tendon i of a group alone, as a one-node element (cubature keeps them
  /// exact): its pull on its node at the node's position and velocity, and
  /// -d(pull)/dx, -d(pull)/dv as add_tangents adds them.
  Eigen::Vector3d node_pull(int group, int i, const Eigen::Vector3d& x_node, const Eigen::Vector3d& v_node,
                            double time) const;
  void node_tangents(int group, int i, const Eigen::Vector3d& x_node, const Eigen::Vector3d& v_node, double time,
                     Eigen::Matrix3d& stiffness, Eigen::Matrix3d& damping) const;
  /// The force the muscle exerts on a group's anchors (sum of reactions, the
  /// viscous part included), dyne.
  Eigen::Vector3d reaction(int group, const Eigen::VectorXd& x, const Eigen::VectorXd& v, double time) const;
  /// Elastic tension of one tendon, dyne.
  double tension(int group, int i, const Eigen::VectorXd& x, double time) const;
  /// For a Newton tangent only (the force is unchanged): each tendon whose
  /// elastic slope dT/dl at positions x is below `fraction` of its toe
  /// slope c1 F0 / l_slack (slack, or low on the knee) gets the difference
  /// along its direction added to `stiffness`. Returns how many did.
  int add_slack_stiffness(const Eigen::VectorXd& x, double time, double fraction,
                          fem::NodalBlockWriter& stiffness) const;

 private:
  std::vector<TendonGroup> m_groups;
};

}  // namespace myofem::muscle
