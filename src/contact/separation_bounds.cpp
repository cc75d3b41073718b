#include "contact/separation_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace myofem::contact {

namespace {

constexpr double unknown = -std::numeric_limits<double>::infinity();

/// max_k |x_k - snapshot_k| over the nodes.
double largest_motion(const Eigen::VectorXd& x, const std::vector<int>& nodes, const Eigen::VectorXd& snapshot) {
  double largest = 0.0;
  for (std::size_t k = 0; k < nodes.size(); ++k)
    largest = std::max(largest, (x.segment<3>(3 * nodes[k]) - snapshot.segment<3>(3 * k)).squaredNorm());
  return std::sqrt(largest);
}

void take_snapshot(const Eigen::VectorXd& x, const std::vector<int>& nodes, Eigen::VectorXd& snapshot) {
  snapshot.resize(3 * static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t k = 0; k < nodes.size(); ++k) snapshot.segment<3>(3 * k) = x.segment<3>(3 * nodes[k]);
}

}  // namespace

SeparationBounds::SeparationBounds(std::vector<std::vector<Group>> groups, std::vector<std::vector<int>> targets,
                                   double skin)
    : m_skin(skin), m_groups(std::move(groups)), m_targets(std::move(targets)) {
  const std::size_t num_bodies = m_groups.size();
  m_target_reference.resize(num_bodies);
  m_drift.assign(num_bodies, 0.0);
  m_snapshot.resize(num_bodies);
  m_motion.resize(num_bodies);
  m_max_spread.resize(num_bodies);
  m_bound.resize(num_bodies);
  m_min_bound.resize(num_bodies);
  for (std::size_t a = 0; a < num_bodies; ++a) {
    const std::size_t num_groups = m_groups[a].size();
    m_snapshot[a].resize(num_groups);
    m_motion[a].assign(num_groups, 0.0);
    m_max_spread[a].assign(num_groups, 0.0);
    m_bound[a].resize(num_groups);
    m_min_bound[a].assign(num_groups, std::vector<double>(num_bodies, unknown));
    for (std::size_t g = 0; g < num_groups; ++g) {
      const std::vector<double>& spreads = m_groups[a][g].spreads;
      m_max_spread[a][g] = spreads.empty() ? 0.0 : *std::max_element(spreads.begin(), spreads.end());
      m_bound[a][g].assign(num_bodies, std::vector<double>(spreads.size(), unknown));
    }
  }
}

void SeparationBounds::start(const Eigen::VectorXd& x) {
  const std::size_t num_bodies = m_groups.size();
  if (!m_started) {
    for (std::size_t b = 0; b < num_bodies; ++b) take_snapshot(x, m_targets[b], m_target_reference[b]);
    for (std::size_t a = 0; a < num_bodies; ++a)
      for (std::size_t g = 0; g < m_groups[a].size(); ++g) take_snapshot(x, m_groups[a][g].hosts, m_snapshot[a][g]);
    m_started = true;
    return;
  }
  // a target that moved more than the skin: its reference taken again, every
  // bound against it lowered by what it moved
  for (std::size_t b = 0; b < num_bodies; ++b) {
    m_drift[b] = largest_motion(x, m_targets[b], m_target_reference[b]);
    if (m_drift[b] <= m_skin) continue;
    for (std::size_t a = 0; a < num_bodies; ++a)
      for (std::size_t g = 0; g < m_groups[a].size(); ++g) {
        for (double& bound : m_bound[a][g][b]) bound -= m_drift[b];
        m_min_bound[a][g][b] -= m_drift[b];
      }
    take_snapshot(x, m_targets[b], m_target_reference[b]);
    m_drift[b] = 0.0;
  }
  // likewise a group of points
  for (std::size_t a = 0; a < num_bodies; ++a)
    for (std::size_t g = 0; g < m_groups[a].size(); ++g) {
      const Group& group = m_groups[a][g];
      double& motion = m_motion[a][g];
      motion = largest_motion(x, group.hosts, m_snapshot[a][g]);
      if (motion <= m_skin) continue;
      for (std::size_t b = 0; b < num_bodies; ++b) {
        std::vector<double>& bounds = m_bound[a][g][b];
        for (std::size_t k = 0; k < bounds.size(); ++k) bounds[k] -= group.spreads[k] * motion;
        m_min_bound[a][g][b] -= m_max_spread[a][g] * motion;
      }
      take_snapshot(x, group.hosts, m_snapshot[a][g]);
      motion = 0.0;
    }
}

void SeparationBounds::record_point(int a, int g, int k, int b, double distance) {
  // the bound at the snapshots: what the point and the target may have moved since
  const double bound = distance - m_groups[a][g].spreads[k] * m_motion[a][g] - m_drift[b];
  double& kept = m_bound[a][g][b][k];
  kept = std::max(kept, bound);
}

void SeparationBounds::record_group(int a, int g, int b, double distance) {
  for (std::size_t k = 0; k < m_groups[a][g].spreads.size(); ++k) record_point(a, g, static_cast<int>(k), b, distance);
  settle(a, g, b);
}

void SeparationBounds::settle(int a, int g, int b) {
  const std::vector<double>& bounds = m_bound[a][g][b];
  m_min_bound[a][g][b] = bounds.empty() ? unknown : *std::min_element(bounds.begin(), bounds.end());
}

}  // namespace myofem::contact
