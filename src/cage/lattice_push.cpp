#include "cage/lattice_push.hpp"

#include <algorithm>
#include <array>

#include "fem/hex20.hpp"

namespace myofem::cage {

namespace {

constexpr double relative_floor = 2e-3;  // of the node's distance from its section's centre
/// How a node's push spreads to its neighbours along the outline and to the
/// same place at the next levels, so that a pushed face bulges smoothly
/// instead of kinking at one node (the bricks keep their quality).
constexpr std::array<double, 3> spread{1.0, 0.6, 0.25};

/// The lattice positions (i, k) of a section's outline, counter-clockwise from (0, 0).
std::vector<std::array<int, 2>> outline_positions(int num_a, int num_b) {
  std::vector<std::array<int, 2>> out;
  const int ni = 2 * num_a, nk = 2 * num_b;
  for (int i = 0; i < ni; ++i) out.push_back({i, 0});
  for (int k = 0; k < nk; ++k) out.push_back({ni, k});
  for (int i = ni; i > 0; --i) out.push_back({i, nk});
  for (int k = nk; k > 0; --k) out.push_back({0, k});
  return out;
}

/// Where a pushed section's quadrilaterals became poor, lets its outline out
/// toward the box around it (whose quadrilaterals are perfect), as little
/// as restores `min_quality`: toward the box the nodes move out, not in.
void restore_quality(SectionLattice& section, double min_quality) {
  if (section_quality(section) >= min_quality) return;
  Eigen::Vector2d lower = Eigen::Vector2d::Constant(INFINITY), upper = -lower;
  for (const auto& node : section.nodes) {
    lower = lower.cwiseMin(node);
    upper = upper.cwiseMax(node);
  }
  SectionLattice box = section;
  for (int k = 0; k < section.num_k(); ++k)
    for (int i = 0; i < section.num_i(); ++i) {
      const Eigen::Vector2d f(double(i) / (section.num_i() - 1), double(k) / (section.num_k() - 1));
      box.at(i, k) = lower + f.cwiseProduct(upper - lower);
    }
  const SectionLattice pushed = section;
  double good = 1.0, bad = 0.0;  // fractions of the way to the box
  for (int step = 0; step < 12; ++step) {
    const double mid = 0.5 * (good + bad);
    for (std::size_t n = 0; n < section.nodes.size(); ++n)
      section.nodes[n] = (1.0 - mid) * pushed.nodes[n] + mid * box.nodes[n];
    (section_quality(section) >= min_quality ? good : bad) = mid;
  }
  for (std::size_t n = 0; n < section.nodes.size(); ++n)
    section.nodes[n] = (1.0 - good) * pushed.nodes[n] + good * box.nodes[n];
}

}  // namespace

void push_lattice_out(CageLattice& lattice, const std::vector<OutsidePoint>& outside, double overshoot, double min_quality) {
  const int ni = 2 * lattice.num_a, nk = 2 * lattice.num_b;
  const std::vector<std::array<int, 2>> outline = outline_positions(lattice.num_a, lattice.num_b);
  const int num_positions = static_cast<int>(outline.size());
  const int num_levels = static_cast<int>(lattice.levels.size());
  // outline position of each lattice position on the outline
  std::vector<int> position_of(static_cast<std::size_t>((ni + 1) * (nk + 1)), -1);
  for (int p = 0; p < num_positions; ++p) position_of[static_cast<std::size_t>(outline[p][0] + (ni + 1) * outline[p][1])] = p;
  // a position is a node at level j unless j is odd and the position is not a corner
  const auto is_node = [&](int p, int j) { return j % 2 == 0 || (outline[p][0] % 2 == 0 && outline[p][1] % 2 == 0); };

  // each point's demand on the outer nodes of its brick
  std::vector<double> demand(static_cast<std::size_t>(num_positions * num_levels), 0.0);
  const auto at = [&](int p, int j) -> double& { return demand[static_cast<std::size_t>(p + num_positions * j)]; };
  for (const OutsidePoint& point : outside) {
    const int ia = point.element % lattice.num_a;
    const int kb = (point.element / lattice.num_a) % lattice.num_b;
    const int jc = point.element / (lattice.num_a * lattice.num_b);
    fem::hex20::ShapeValues weights;
    fem::hex20::shape_functions(point.xi, weights);
    double sum = 0.0;
    for (int n = 0; n < fem::hex20::num_nodes; ++n) {
      const LatticeIndex l = lattice_index(ia, kb, jc, n);
      if (weights[n] > 0.0 && position_of[static_cast<std::size_t>(l.i + (ni + 1) * l.k)] >= 0) sum += weights[n] * weights[n];
    }
    if (!(sum > 0.0)) continue;
    for (int n = 0; n < fem::hex20::num_nodes; ++n) {
      const LatticeIndex l = lattice_index(ia, kb, jc, n);
      const int p = position_of[static_cast<std::size_t>(l.i + (ni + 1) * l.k)];
      if (!(weights[n] > 0.0) || p < 0) continue;
      at(p, l.j) = std::max(at(p, l.j), overshoot * point.distance * weights[n] / sum);
    }
  }

  // spread along each outline (over that level's nodes), then along the levels
  std::vector<double> spread_along = demand;
  for (int j = 0; j < num_levels; ++j) {
    const int step = j % 2 == 0 ? 1 : 2;
    for (int p = 0; p < num_positions; p += step) {
      const double d = at(p, j);
      if (!(d > 0.0)) continue;
      for (int r = 1; r < static_cast<int>(spread.size()); ++r)
        for (int q : {p - r * step, p + r * step}) {
          const int wrapped = ((q % num_positions) + num_positions) % num_positions;
          double& target = spread_along[static_cast<std::size_t>(wrapped + num_positions * j)];
          target = std::max(target, spread[r] * d);
        }
    }
  }
  std::vector<double> total = spread_along;
  for (int j = 0; j < num_levels; ++j)
    for (int p = 0; p < num_positions; ++p) {
      const double d = spread_along[static_cast<std::size_t>(p + num_positions * j)];
      if (!(d > 0.0)) continue;
      for (int r = 1; r < static_cast<int>(spread.size()); ++r)
        for (int level : {j - r, j + r})
          if (level >= 0 && level < num_levels && is_node(p, level)) {
            double& target = total[static_cast<std::size_t>(p + num_positions * level)];
            target = std::max(target, spread[r] * d);
          }
    }

  for (int j = 0; j < num_levels; ++j) {
    SectionLattice& section = lattice.levels[static_cast<std::size_t>(j)];
    const int step = j % 2 == 0 ? 1 : 2;  // this level's nodes on the outline
    // each outline node moves along the outline's outward normal there (the
    // outline runs counter-clockwise), from its neighbours' chord
    std::vector<Eigen::Vector2d> moved(static_cast<std::size_t>(num_positions), Eigen::Vector2d::Zero());
    bool changed = false;
    for (int p = 0; p < num_positions; p += step) {
      const double amount = total[static_cast<std::size_t>(p + num_positions * j)];
      if (!(amount > 0.0)) continue;
      const auto& prev = outline[static_cast<std::size_t>((p - step + num_positions) % num_positions)];
      const auto& next = outline[static_cast<std::size_t>((p + step) % num_positions)];
      const Eigen::Vector2d chord = section.at(next[0], next[1]) - section.at(prev[0], prev[1]);
      const Eigen::Vector2d& node = section.at(outline[p][0], outline[p][1]);
      if (!(chord.norm() > 0.0)) continue;
      const Eigen::Vector2d normal = Eigen::Vector2d(chord[1], -chord[0]).normalized();
      // and a little more, so that a point just outside needs one round
      moved[static_cast<std::size_t>(p)] = (amount + relative_floor * (node - section.centre).norm()) * normal;
      changed = true;
    }
    for (int p = 0; p < num_positions; p += step) section.at(outline[p][0], outline[p][1]) += moved[static_cast<std::size_t>(p)];
    if (!changed) continue;
    // at a level of longitudinal mid-edge nodes only the corner positions are
    // nodes: the unused mid positions of its outline follow their corners
    if (j % 2 == 1) {
      for (int i = 1; i < ni; i += 2) {
        section.at(i, 0) = 0.5 * (section.at(i - 1, 0) + section.at(i + 1, 0));
        section.at(i, nk) = 0.5 * (section.at(i - 1, nk) + section.at(i + 1, nk));
      }
      for (int k = 1; k < nk; k += 2) {
        section.at(0, k) = 0.5 * (section.at(0, k - 1) + section.at(0, k + 1));
        section.at(ni, k) = 0.5 * (section.at(ni, k - 1) + section.at(ni, k + 1));
      }
    }
    fill_interior(section);
    restore_quality(section, min_quality);
  }
}

}  // namespace myofem::cage
