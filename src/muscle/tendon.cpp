#include "muscle/tendon.hpp"

#include <algorithm>
#include <cmath>

#include "muscle/zajac_curves.hpp"

namespace myofem::muscle {

namespace {

constexpr double min_length = 1e-12;  // cm

struct TendonPull {
  Eigen::Vector3d direction;  ///< from the node toward the anchor
  double length;              ///< cm
  double tension;             ///< elastic + viscous, >= 0, dyne
  double stiffness;           ///< dT/dl at a fixed dl/dt, dyne/cm
  double damping;             ///< dT/d(dl/dt), dyne s/cm
  /// the relative velocity v_anchor - v_node across the tendon, cm/s: as the
  /// tendon turns, its dl/dt changes with x too
  Eigen::Vector3d across = Eigen::Vector3d::Zero();
};

/// The pull of tendon i; v null: the elastic tension alone.
TendonPull tendon_pull(const TendonGroup& group, int i, const Eigen::Vector3d& x_node, const Eigen::Vector3d* v_node,
                       double time) {
  const auto index = static_cast<std::size_t>(i);
  const Eigen::Vector3d r = group.anchor(i, time) - x_node;
  const double length = r.norm();
  if (length < min_length) return {Eigen::Vector3d::Zero(), length, 0.0, 0.0, 0.0};
  const Eigen::Vector3d direction = r / length;
  const double rest = group.rest_lengths[index];
  const double max_force = group.max_forces[index];
  const double strain = (length - group.payout(time) - rest) / rest;
  const CurveValue f = tendon_force_strain(strain);
  const double elastic = max_force * f.value, stiffness = max_force * f.slope / rest;
  TendonPull pull{direction, length, elastic, stiffness, 0.0};
  if (!v_node || elastic <= 0.0 || group.damping_ratio <= 0.0 || index >= group.node_masses.size()) return pull;

  // the rate of the tendon's own length (the payout lengthens the rope it
  // hangs on, not the tendon)
  const Eigen::Vector3d relative = group.anchor_velocity(time) - *v_node;
  const double rate = direction.dot(relative) - group.payout.rate(time);
  // f_T'' by a central difference (the curve is C2 but returns f and f' only)
  constexpr double h = 1e-7;
  const double curvature =
      (tendon_force_strain(strain + h).slope - tendon_force_strain(std::max(strain - h, 0.0)).slope) /
      (strain + h - std::max(strain - h, 0.0));
  const ViscoelasticTension t = viscoelastic_tension(elastic, stiffness, max_force * curvature / (rest * rest), rate,
                                                     group.damping_ratio, group.node_masses[index]);
  pull.tension = t.tension;
  pull.stiffness = t.stiffness;
  pull.damping = t.damping;
  pull.across = relative - direction.dot(relative) * direction;
  return pull;
}

/// The pull of tendon i on full 3n positions x and velocities v (null: the elastic tension alone).
TendonPull tendon_pull(const TendonGroup& group, int i, const Eigen::VectorXd& x, const Eigen::VectorXd* v,
                       double time) {
  const int node = group.nodes[static_cast<std::size_t>(i)];
  const Eigen::Vector3d v_node = v ? Eigen::Vector3d(v->segment<3>(3 * node)) : Eigen::Vector3d::Zero();
  return tendon_pull(group, i, x.segment<3>(3 * node), v ? &v_node : nullptr, time);
}

/// -d(T d)/dx of one tendon: the pull depends on x through r = anchor - x,
/// and its viscous part through dl/dt = d . (v_anchor - v_node) as d turns:
///   K = S d d^T + (T / l) (I - d d^T) + (dT/dl') / l  d w^T,
/// w the relative velocity across the tendon.
Eigen::Matrix3d tendon_stiffness(const TendonPull& pull) {
  const Eigen::Matrix3d dd = pull.direction * pull.direction.transpose();
  Eigen::Matrix3d k = pull.stiffness * dd + pull.tension / pull.length * (Eigen::Matrix3d::Identity() - dd);
  if (pull.damping > 0.0) k += (pull.damping / pull.length) * pull.direction * pull.across.transpose();
  return k;
}

}  // namespace

ViscoelasticTension viscoelastic_tension(double elastic, double stiffness, double stiffness_slope, double rate,
                                         double damping_ratio, double node_mass) {
  if (!(elastic > 0.0)) return {0.0, 0.0, 0.0};
  const double k = std::max(stiffness, 0.0);
  const double c = 2.0 * damping_ratio * std::sqrt(k * std::max(node_mass, 0.0));
  // c = 2 zeta sqrt(k m): dc/dl = c k' / (2 k)
  const double c_slope = k > 0.0 ? c * stiffness_slope / (2.0 * k) : 0.0;
  const double viscous = c * rate;
  if (viscous >= 0.0) return {elastic + viscous, stiffness + c_slope * rate, c};
  // shortening fast: a tendon does not push. T = F_e exp(s), s = c l' / F_e:
  // dT/dl = e^s (F_e' (1 - s) + c' l'), dT/dl' = c e^s
  const double s = viscous / elastic, e = std::exp(s);
  return {elastic * e, e * (stiffness * (1.0 - s) + c_slope * rate), c * e};
}

double SlackPayout::operator()(double time) const {
  if (amount == 0.0 || time <= start) return 0.0;
  if (time >= start + duration) return amount;
  const double x = (time - start) / duration;
  return amount * x * x * (3.0 - 2.0 * x);
}

double SlackPayout::rate(double time) const {
  if (amount == 0.0 || time <= start || time >= start + duration) return 0.0;
  const double x = (time - start) / duration;
  return amount / duration * 6.0 * x * (1.0 - x);
}

bool TendonSet::damped() const {
  for (const auto& g : m_groups)
    if (g.damping_ratio > 0.0 && !g.node_masses.empty()) return true;
  return false;
}

int TendonSet::num_tendons() const {
  int n = 0;
  for (const auto& g : m_groups) n += g.size();
  return n;
}

int TendonSet::find(const std::string& name) const {
  for (std::size_t i = 0; i < m_groups.size(); ++i)
    if (m_groups[i].name == name) return static_cast<int>(i);
  return -1;
}

void TendonSet::add_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double time,
                           Eigen::VectorXd& force) const {
  for (const auto& group : m_groups)
    for (int i = 0; i < group.size(); ++i) {
      const TendonPull pull = tendon_pull(group, i, x, &v, time);
      force.segment<3>(3 * group.nodes[static_cast<std::size_t>(i)]) += pull.tension * pull.direction;
    }
}

void TendonSet::add_tangents(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double time,
                             fem::NodalBlockWriter& stiffness, fem::NodalBlockWriter& damping) const {
  for (const auto& group : m_groups)
    for (int i = 0; i < group.size(); ++i) {
      const TendonPull pull = tendon_pull(group, i, x, &v, time);
      if (pull.tension <= 0.0 && pull.stiffness <= 0.0) continue;
      const int node = group.nodes[static_cast<std::size_t>(i)];
      stiffness.add(node, node, tendon_stiffness(pull));
      // dl/dt = d . (v_anchor - v_node): -d(T d)/dv_node = (dT/dl') d d^T
      if (pull.damping > 0.0) damping.add(node, node, pull.damping * pull.direction * pull.direction.transpose());
    }
}

int TendonSet::add_slack_stiffness(const Eigen::VectorXd& x, double time, double fraction,
                                   fem::NodalBlockWriter& stiffness) const {
  int count = 0;
  for (const auto& group : m_groups)
    for (int i = 0; i < group.size(); ++i) {
      const TendonPull pull = tendon_pull(group, i, x, nullptr, time);
      if (pull.length < min_length) continue;
      const auto index = static_cast<std::size_t>(i);
      const double floor = fraction * group.max_forces[index] * tendon_toe_linear / group.rest_lengths[index];
      if (!(pull.stiffness < floor)) continue;
      stiffness.add(group.nodes[index], group.nodes[index],
                    (floor - pull.stiffness) * pull.direction * pull.direction.transpose());
      ++count;
    }
  return count;
}

Eigen::Vector3d TendonSet::node_pull(int group, int i, const Eigen::Vector3d& x_node, const Eigen::Vector3d& v_node,
                                     double time) const {
  const TendonPull pull = tendon_pull(m_groups[static_cast<std::size_t>(group)], i, x_node, &v_node, time);
  return pull.tension * pull.direction;
}

void TendonSet::node_tangents(int group, int i, const Eigen::Vector3d& x_node, const Eigen::Vector3d& v_node,
                              double time, Eigen::Matrix3d& stiffness, Eigen::Matrix3d& damping) const {
  const TendonPull pull = tendon_pull(m_groups[static_cast<std::size_t>(group)], i, x_node, &v_node, time);
  stiffness.setZero();
  damping.setZero();
  if (pull.tension <= 0.0 && pull.stiffness <= 0.0) return;
  stiffness = tendon_stiffness(pull);
  if (pull.damping > 0.0) damping = pull.damping * pull.direction * pull.direction.transpose();
}

Eigen::Vector3d TendonSet::reaction(int group_index, const Eigen::VectorXd& x, const Eigen::VectorXd& v,
                                    double time) const {
  const auto& group = m_groups[static_cast<std::size_t>(group_index)];
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int i = 0; i < group.size(); ++i) {
    const TendonPull pull = tendon_pull(group, i, x, &v, time);
    total -= pull.tension * pull.direction;
  }
  return total;
}

double TendonSet::tension(int group, int i, const Eigen::VectorXd& x, double time) const {
  return tendon_pull(m_groups[static_cast<std::size_t>(group)], i, x, nullptr, time).tension;
}

}  // namespace myofem::muscle
