#pragma once
/// @file tendon.hpp
/// Tendons: each one ties a mesh node to a world point (bone, clamp) and pulls
/// with F0_t f_T(strain) along their joining line; slack (zero force) when
/// shorter than its rest length. A group's anchors may move on a
/// prescribed schedule (the clamp of the experiments).

#include <Eigen/Core>

#include <string>
#include <vector>

#include "fem/nodal_block_writer.hpp"
#include "muscle/activation.hpp"

namespace myofem::muscle {

/// A prescribed piecewise-linear anchor displacement, cm, against time.
struct AnchorMotion {
  PiecewiseLinear dx, dy, dz;
  Eigen::Vector3d operator()(double time) const { return {dx(time), dy(time), dz(time)}; }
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

  int size() const { return static_cast<int>(nodes.size()); }
  Eigen::Vector3d anchor(int i, double time) const { return anchors[i] + motion(time) + extra_offset; }
};

class TendonSet {
 public:
  TendonSet() = default;
  explicit TendonSet(std::vector<TendonGroup> groups) : m_groups(std::move(groups)) {}

  const std::vector<TendonGroup>& groups() const { return m_groups; }
  std::vector<TendonGroup>& groups() { return m_groups; }
  int num_tendons() const;
  /// Index of the group called `name`, or -1.
  int find(const std::string& name) const;

  /// force += the tendons' pull on their nodes (full 3n, dyne), at positions x.
  void add_forces(const Eigen::VectorXd& x, double time, Eigen::VectorXd& force) const;
  /// stiffness += -d(force)/dx (symmetric).
  void add_tangents(const Eigen::VectorXd& x, double time, fem::NodalBlockWriter& stiffness) const;
  /// Stiffness-proportional damping: force -= beta K_t v (K_t as add_tangents).
  void add_stiffness_damping(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double time, double beta,
                             Eigen::VectorXd& force) const;
  /// The force the muscle exerts on a group's anchors (sum of reactions), dyne.
  Eigen::Vector3d reaction(int group, const Eigen::VectorXd& x, double time) const;
  /// Tension of one tendon, dyne.
  double tension(int group, int i, const Eigen::VectorXd& x, double time) const;

 private:
  std::vector<TendonGroup> m_groups;
};

}  // namespace myofem::muscle
