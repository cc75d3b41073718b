#pragma once
/// @file separation_bounds.hpp
/// Lower bounds on how far each contact point of one body is from each other
/// body, kept from one evaluation to the next (a "Verlet skin", as molecular
/// dynamics keeps neighbour lists), so that a point that was far from a body
/// is not searched for again until the two may have come within reach.
///
/// A point's position is x = sum_k N_k x_k over its group's host nodes (a
/// boundary node is a group of one host, weight 1). Each group keeps a
/// snapshot H0 of its hosts and each target body a reference Y0 of its
/// boundary nodes; a point stores L, a lower bound on the distance from its
/// snapshot position p0 = sum N_k H0_k to the target's surface at Y0, known
/// to lie outside it. With mu = max_k |x_k - H0_k| and delta = max_v |y_v - Y0_v|
/// now, the point is at least
///   d(x) >= L - s mu - delta,     s = sum_k |N_k|
/// from the target (|x - p0| <= s mu; the triangles move with their corners,
/// by at most delta; the unsigned distance is 1-Lipschitz in both), and
/// outside it: on the straight path from then to now the distance stays
/// above zero, so the point never crosses the surface. Where the bound
/// exceeds the reach, the point is certainly out of reach: skipping it
/// changes nothing in the result. A group or target that has moved by more
/// than the skin is re-based (its snapshot taken again, its bounds lowered
/// by what it moved), which keeps the bounds valid and tight enough.

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace myofem::contact {

class SeparationBounds {
 public:
  /// One group of points that share their host nodes.
  struct Group {
    std::vector<int> hosts;        ///< combined node indices
    std::vector<double> spreads;   ///< per point: sum_k |N_k| (1 for a node)
  };

  /// @param[in] groups per body, its point groups
  /// @param[in] targets per body, its boundary nodes (combined indices): what the others keep out of
  /// @param[in] skin cm: a group or target is re-based when it has moved farther than this
  SeparationBounds(std::vector<std::vector<Group>> groups, std::vector<std::vector<int>> targets, double skin);

  /// Measures each group's and target's motion at x (combined positions,
  /// 3 #nodes, cm) and re-bases those that moved more than the skin.
  void start(const Eigen::VectorXd& x);

  /// Whether every point of body a's group g is certainly farther than
  /// `reach` from body b (and outside it).
  bool group_clear(int a, int g, int b, double reach) const {
    return m_min_bound[a][g][b] - m_max_spread[a][g] * m_motion[a][g] - m_drift[b] > reach + round_off;
  }
  /// The same for point k of the group.
  bool point_clear(int a, int g, int k, int b, double reach) const {
    return m_bound[a][g][b][k] - m_groups[a][g].spreads[k] * m_motion[a][g] - m_drift[b] > reach + round_off;
  }
  /// Records that point k of body a's group g is, at the x of start(), at
  /// least `distance` (cm, > 0) from body b and outside it.
  void record_point(int a, int g, int k, int b, double distance);
  /// The same for every point of the group.
  void record_group(int a, int g, int b, double distance);
  /// Recomputes the group's least bound after its points' were recorded.
  void settle(int a, int g, int b);

 private:
  /// cm: a bound must clear the reach by this much, so that the round-off in
  /// it never skips a point the exact test would keep
  static constexpr double round_off = 1e-9;
  double m_skin;
  std::vector<std::vector<Group>> m_groups;
  std::vector<std::vector<int>> m_targets;
  std::vector<Eigen::VectorXd> m_target_reference;         // per body: 3 per boundary node
  std::vector<double> m_drift;                             // per body, delta
  std::vector<std::vector<Eigen::VectorXd>> m_snapshot;    // per body, group: 3 per host
  std::vector<std::vector<double>> m_motion;               // per body, group: mu
  std::vector<std::vector<double>> m_max_spread;           // per body, group
  std::vector<std::vector<std::vector<std::vector<double>>>> m_bound;  // per body, group, target, point: L
  std::vector<std::vector<std::vector<double>>> m_min_bound;           // per body, group, target: min L
  bool m_started = false;
};

}  // namespace myofem::contact
