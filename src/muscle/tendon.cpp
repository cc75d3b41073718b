#include "muscle/tendon.hpp"

#include "muscle/zajac_curves.hpp"

namespace myofem::muscle {

namespace {

constexpr double min_length = 1e-12;  // cm

struct TendonPull {
  Eigen::Vector3d direction;  ///< from the node toward the anchor
  double length;              ///< cm
  double tension;             ///< dyne
  double stiffness;           ///< dT/dl, dyne/cm
};

TendonPull tendon_pull(const TendonGroup& group, int i, const Eigen::VectorXd& x, double time) {
  const Eigen::Vector3d r = group.anchor(i, time) - x.segment<3>(3 * group.nodes[i]);
  const double length = r.norm();
  if (length < min_length) return {Eigen::Vector3d::Zero(), length, 0.0, 0.0};
  const double rest = group.rest_lengths[i];
  const CurveValue f = tendon_force_strain((length - rest) / rest);
  return {r / length, length, group.max_forces[i] * f.value, group.max_forces[i] * f.slope / rest};
}

}  // namespace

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

void TendonSet::add_forces(const Eigen::VectorXd& x, double time, Eigen::VectorXd& force) const {
  for (const auto& group : m_groups)
    for (int i = 0; i < group.size(); ++i) {
      const TendonPull pull = tendon_pull(group, i, x, time);
      force.segment<3>(3 * group.nodes[i]) += pull.tension * pull.direction;
    }
}

namespace {

/// -d(T d)/dx of one tendon: the pull depends on x through r = anchor - x.
Eigen::Matrix3d tendon_stiffness(const TendonPull& pull) {
  const Eigen::Matrix3d dd = pull.direction * pull.direction.transpose();
  return pull.stiffness * dd + pull.tension / pull.length * (Eigen::Matrix3d::Identity() - dd);
}

}  // namespace

void TendonSet::add_tangents(const Eigen::VectorXd& x, double time, fem::NodalBlockWriter& stiffness) const {
  for (const auto& group : m_groups)
    for (int i = 0; i < group.size(); ++i) {
      const TendonPull pull = tendon_pull(group, i, x, time);
      if (pull.tension <= 0.0 && pull.stiffness <= 0.0) continue;
      stiffness.add(group.nodes[i], group.nodes[i], tendon_stiffness(pull));
    }
}

void TendonSet::add_stiffness_damping(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double time, double beta,
                                      Eigen::VectorXd& force) const {
  for (const auto& group : m_groups)
    for (int i = 0; i < group.size(); ++i) {
      const TendonPull pull = tendon_pull(group, i, x, time);
      if (pull.tension <= 0.0 && pull.stiffness <= 0.0) continue;
      const int node = group.nodes[i];
      force.segment<3>(3 * node) -= beta * tendon_stiffness(pull) * v.segment<3>(3 * node);
    }
}

Eigen::Vector3d TendonSet::reaction(int group_index, const Eigen::VectorXd& x, double time) const {
  const auto& group = m_groups[group_index];
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int i = 0; i < group.size(); ++i) {
    const TendonPull pull = tendon_pull(group, i, x, time);
    total -= pull.tension * pull.direction;
  }
  return total;
}

double TendonSet::tension(int group, int i, const Eigen::VectorXd& x, double time) const {
  return tendon_pull(m_groups[group], i, x, time).tension;
}

}  // namespace myofem::muscle
