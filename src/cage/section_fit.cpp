#include "cage/section_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace myofem::cage {

namespace {

constexpr double max_side_depth = 0.6;    // how far a side node may go in, of the half-width
constexpr double max_corner_depth = 0.6;  // likewise a corner, along each coordinate
constexpr int num_angular_bins = 720;     // the points that can decide the fit: the farthest per bin
constexpr int max_push_rounds = 60;
constexpr int outline_samples = 8;
constexpr double box_slack = 2e-3;        // the box's growth beyond the points (with their margin)

/// One node of the lattice's boundary, counter-clockwise from (0, 0).
struct BoundaryNode {
  int i, k;
  int side;     ///< 0 bottom (k = 0), 1 right (i = 2A), 2 top (k = 2B), 3 left (i = 0)
  bool corner;  ///< the first node of its side is a corner
};

std::vector<BoundaryNode> boundary_nodes(int num_a, int num_b) {
  std::vector<BoundaryNode> nodes;
  const int ni = 2 * num_a, nk = 2 * num_b;
  for (int i = 0; i < ni; ++i) nodes.push_back({i, 0, 0, i == 0});
  for (int k = 0; k < nk; ++k) nodes.push_back({ni, k, 1, k == 0});
  for (int i = ni; i > 0; --i) nodes.push_back({i, nk, 2, i == ni});
  for (int k = nk; k > 0; --k) nodes.push_back({0, k, 3, k == nk});
  return nodes;
}

/// The box (normalised coordinates u, v in [-1, 1]) and the depths of the
/// boundary nodes: corners move in along the diagonal by `depth` in each
/// coordinate, side nodes along the side's normal, their position along the
/// side evenly between its two corners.
struct Fit {
  int num_a, num_b;
  Eigen::Vector2d centre, half;         // the box, cm
  std::vector<BoundaryNode> boundary;
  std::vector<double> depth;            // per boundary node

  /// The corner of quadrant (su, sv) in normalised coordinates.
  Eigen::Vector2d corner(int su, int sv) const {
    const int ni = 2 * num_a, nk = 2 * num_b;
    const int i = su > 0 ? ni : 0, k = sv > 0 ? nk : 0;
    for (std::size_t n = 0; n < boundary.size(); ++n)
      if (boundary[n].corner && boundary[n].i == i && boundary[n].k == k)
        return {su * (1.0 - depth[n]), sv * (1.0 - depth[n])};
    return {double(su), double(sv)};
  }

  /// Normalised position of boundary node n.
  Eigen::Vector2d normalised(std::size_t n) const {
    const BoundaryNode& b = boundary[n];
    if (b.corner) return corner(b.i > 0 ? 1 : -1, b.k > 0 ? 1 : -1);
    const double d = depth[n];
    switch (b.side) {
      case 0: {
        const Eigen::Vector2d lo = corner(-1, -1), hi = corner(1, -1);
        const double f = double(b.i) / (2 * num_a);
        return {lo[0] + f * (hi[0] - lo[0]), -1.0 + d};
      }
      case 1: {
        const Eigen::Vector2d lo = corner(1, -1), hi = corner(1, 1);
        const double f = double(b.k) / (2 * num_b);
        return {1.0 - d, lo[1] + f * (hi[1] - lo[1])};
      }
      case 2: {
        const Eigen::Vector2d lo = corner(-1, 1), hi = corner(1, 1);
        const double f = double(b.i) / (2 * num_a);
        return {lo[0] + f * (hi[0] - lo[0]), 1.0 - d};
      }
      default: {
        const Eigen::Vector2d lo = corner(-1, -1), hi = corner(-1, 1);
        const double f = double(b.k) / (2 * num_b);
        return {-1.0 + d, lo[1] + f * (hi[1] - lo[1])};
      }
    }
  }

  SectionLattice lattice() const {
    SectionLattice out;
    out.num_a = num_a;
    out.num_b = num_b;
    out.centre = centre;
    out.nodes.assign(static_cast<std::size_t>(out.num_i() * out.num_k()), Eigen::Vector2d::Zero());
    for (std::size_t n = 0; n < boundary.size(); ++n)
      out.at(boundary[n].i, boundary[n].k) = centre + half.cwiseProduct(normalised(n));
    fill_interior(out);
    return out;
  }
};

/// Lagrange weights of a quadratic edge at t in [-1, 1]: first, mid, last node.
std::array<double, 3> edge_weights(double t) { return {0.5 * t * (t - 1.0), 1.0 - t * t, 0.5 * t * (t + 1.0)}; }

/// The point of the closed outline nearest `p`: the segment index and the
/// fraction along it, and the distance.
double nearest_on_outline(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& p, int& segment,
                          double& fraction) {
  double best = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(outline.size());
  for (int s = 0; s < n; ++s) {
    const Eigen::Vector2d a = outline[s], ab = outline[(s + 1) % n] - a;
    const double len2 = ab.squaredNorm();
    const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + f * ab - p).norm();
    if (d < best) {
      best = d;
      segment = s;
      fraction = f;
    }
  }
  return best;
}

/// The farthest point (in normalised coordinates) in each angular bin about the centre.
std::vector<Eigen::Vector2d> deciding_points(const std::vector<Eigen::Vector2d>& points) {
  std::vector<int> best(num_angular_bins, -1);
  std::vector<double> radius(num_angular_bins, -1.0);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const double r = points[p].norm();
    const double angle = std::atan2(points[p][1], points[p][0]);
    int bin = static_cast<int>(std::floor((angle + M_PI) / (2.0 * M_PI) * num_angular_bins));
    bin = std::clamp(bin, 0, num_angular_bins - 1);
    if (r > radius[bin]) {
      radius[bin] = r;
      best[bin] = static_cast<int>(p);
    }
  }
  std::vector<Eigen::Vector2d> out;
  for (int b = 0; b < num_angular_bins; ++b)
    if (best[b] >= 0) out.push_back(points[static_cast<std::size_t>(best[b])]);
  return out;
}

/// The outline in normalised coordinates.
std::vector<Eigen::Vector2d> normalised_outline(const Fit& fit) {
  SectionLattice unit = fit.lattice();
  for (auto& node : unit.nodes) node = (node - fit.centre).cwiseQuotient(fit.half);
  return section_outline(unit, outline_samples);
}

/// Pushes boundary nodes out until every point is inside; false when the
/// rounds ran out (the caller then falls back to the box).
bool push_out(Fit& fit, const std::vector<Eigen::Vector2d>& points) {
  const std::size_t num_boundary = fit.boundary.size();
  for (int round = 0; round < max_push_rounds; ++round) {
    const std::vector<Eigen::Vector2d> outline = normalised_outline(fit);
    std::vector<double> demand(num_boundary, 0.0);
    bool any = false;
    for (const Eigen::Vector2d& p : points) {
      if (polygon_contains(outline, p)) continue;
      any = true;
      int segment = 0;
      double fraction = 0.0;
      const double distance = nearest_on_outline(outline, p, segment, fraction);
      // the quadratic edge the segment belongs to, and where on it
      const int edge = segment / outline_samples;
      const double t = -1.0 + 2.0 * (segment % outline_samples + fraction) / outline_samples;
      const std::array<double, 3> w = edge_weights(t);
      // the least outward moves of the edge's nodes that move the curve at t
      // out by the distance: in proportion to their weights, among the nodes
      // that can still move out (depth > 0)
      std::array<std::size_t, 3> node;
      double sum = 0.0;
      for (int j = 0; j < 3; ++j) {
        node[j] = static_cast<std::size_t>(2 * edge + j) % num_boundary;
        if (w[j] > 0.0 && fit.depth[node[j]] > 0.0) sum += w[j] * w[j];
      }
      if (!(sum > 0.0)) continue;
      const double push = distance + 1e-3;
      for (int j = 0; j < 3; ++j)
        if (w[j] > 0.0 && fit.depth[node[j]] > 0.0) demand[node[j]] = std::max(demand[node[j]], push * w[j] / sum);
    }
    if (!any) return true;
    bool moved = false;
    for (std::size_t n = 0; n < num_boundary; ++n) {
      const double next = std::max(0.0, fit.depth[n] - demand[n]);
      moved = moved || next != fit.depth[n];
      fit.depth[n] = next;
    }
    if (!moved) return false;
  }
  return false;
}

}  // namespace

void fill_interior(SectionLattice& lattice) {
  const int ni = lattice.num_i() - 1, nk = lattice.num_k() - 1;
  const Eigen::Vector2d p00 = lattice.at(0, 0), p10 = lattice.at(ni, 0), p01 = lattice.at(0, nk), p11 = lattice.at(ni, nk);
  for (int k = 1; k < nk; ++k)
    for (int i = 1; i < ni; ++i) {
      const double x = double(i) / ni, y = double(k) / nk;
      lattice.at(i, k) = (1 - x) * lattice.at(0, k) + x * lattice.at(ni, k) + (1 - y) * lattice.at(i, 0) +
                         y * lattice.at(i, nk) -
                         ((1 - x) * (1 - y) * p00 + x * (1 - y) * p10 + (1 - x) * y * p01 + x * y * p11);
    }
}

double section_quality(const SectionLattice& lattice) {
  // the 8-node quadrilateral: corners (-1,-1) (1,-1) (1,1) (-1,1), then the
  // mid-edge nodes (0,-1) (1,0) (0,1) (-1,0)
  static const std::array<std::array<int, 2>, 8> natural{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}}};
  const double g = std::sqrt(0.6);
  std::vector<Eigen::Vector2d> points;
  for (double x : {-g, 0.0, g})
    for (double y : {-g, 0.0, g}) points.emplace_back(x, y);
  for (const auto& c : natural) points.emplace_back(c[0], c[1]);
  double worst = 1.0;
  for (int kb = 0; kb < lattice.num_b; ++kb)
    for (int ia = 0; ia < lattice.num_a; ++ia) {
      std::array<Eigen::Vector2d, 8> x;
      for (int n = 0; n < 8; ++n) x[n] = lattice.at(2 * ia + 1 + natural[n][0], 2 * kb + 1 + natural[n][1]);
      for (const Eigen::Vector2d& p : points) {
        Eigen::Vector2d dxi = Eigen::Vector2d::Zero(), deta = Eigen::Vector2d::Zero();
        for (int n = 0; n < 8; ++n) {
          const double xi = natural[n][0], eta = natural[n][1];
          double dn_dxi, dn_deta;
          if (xi != 0 && eta != 0) {
            dn_dxi = 0.25 * xi * (1 + eta * p[1]) * (2 * xi * p[0] + eta * p[1]);
            dn_deta = 0.25 * eta * (1 + xi * p[0]) * (xi * p[0] + 2 * eta * p[1]);
          } else if (xi == 0) {
            dn_dxi = -p[0] * (1 + eta * p[1]);
            dn_deta = 0.5 * eta * (1 - p[0] * p[0]);
          } else {
            dn_dxi = 0.5 * xi * (1 - p[1] * p[1]);
            dn_deta = -p[1] * (1 + xi * p[0]);
          }
          dxi += dn_dxi * x[n];
          deta += dn_deta * x[n];
        }
        const double det = dxi[0] * deta[1] - dxi[1] * deta[0];
        const double scale = dxi.norm() * deta.norm();
        worst = std::min(worst, scale > 0.0 ? det / scale : -1.0);
      }
    }
  return worst;
}

std::vector<Eigen::Vector2d> section_outline(const SectionLattice& lattice, int per_edge) {
  const std::vector<BoundaryNode> boundary = boundary_nodes(lattice.num_a, lattice.num_b);
  const std::size_t n = boundary.size();
  std::vector<Eigen::Vector2d> outline;
  outline.reserve(n / 2 * static_cast<std::size_t>(per_edge));
  for (std::size_t e = 0; e < n / 2; ++e) {
    const Eigen::Vector2d& a = lattice.at(boundary[2 * e].i, boundary[2 * e].k);
    const Eigen::Vector2d& m = lattice.at(boundary[2 * e + 1].i, boundary[2 * e + 1].k);
    const Eigen::Vector2d& b = lattice.at(boundary[(2 * e + 2) % n].i, boundary[(2 * e + 2) % n].k);
    for (int s = 0; s < per_edge; ++s) {
      const std::array<double, 3> w = edge_weights(-1.0 + 2.0 * s / per_edge);
      outline.push_back(w[0] * a + w[1] * m + w[2] * b);
    }
  }
  return outline;
}

bool polygon_contains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a[1] > point[1]) != (b[1] > point[1]) &&
        point[0] < (b[0] - a[0]) * (point[1] - a[1]) / (b[1] - a[1]) + a[0])
      inside = !inside;
  }
  return inside;
}

double section_area(const SectionLattice& lattice) {
  const std::vector<Eigen::Vector2d> outline = section_outline(lattice, 16);
  double area = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Eigen::Vector2d& a = outline[i];
    const Eigen::Vector2d& b = outline[(i + 1) % outline.size()];
    area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
  }
  return area;
}

SectionLattice fit_section(const std::vector<Eigen::Vector2d>& raw_points, const SectionFitOptions& options) {
  Fit fit;
  fit.num_a = options.num_a;
  fit.num_b = options.num_b;
  fit.boundary = boundary_nodes(options.num_a, options.num_b);
  fit.depth.assign(fit.boundary.size(), 0.0);

  // the box: the points' bounds, grown by the margin and to the least size
  Eigen::Vector2d lower = Eigen::Vector2d::Constant(INFINITY), upper = -lower;
  for (const auto& p : raw_points) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  if (raw_points.empty()) lower = upper = options.empty_centre;
  const Eigen::Vector2d middle = 0.5 * (lower + upper);
  // the margin: each point moved away from the middle by that fraction of its offset
  std::vector<Eigen::Vector2d> points;
  points.reserve(raw_points.size());
  for (const auto& p : raw_points) points.push_back(middle + (1.0 + options.margin) * (p - middle));
  lower = upper = middle;
  for (const auto& p : points) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  fit.centre = 0.5 * (lower + upper);
  fit.half = (0.5 * (upper - lower)).cwiseMax(options.min_half_extent);
  fit.half = fit.half.cwiseMax(Eigen::Vector2d::Constant(1e-12 * std::max(1.0, fit.half.maxCoeff())));
  // the extreme points strictly inside the box, so that the box holds every point
  fit.half *= 1.0 + box_slack;

  // normalised, and only those that can decide the fit
  std::vector<Eigen::Vector2d> all;
  all.reserve(points.size());
  for (const auto& p : points) all.push_back((p - fit.centre).cwiseQuotient(fit.half));
  std::vector<Eigen::Vector2d> deciding = deciding_points(all);

  // no points: the least box as it is
  if (raw_points.empty()) return fit.lattice();

  // first guess: corners at the points' support along the diagonal, side
  // nodes at their envelope
  for (std::size_t n = 0; n < fit.boundary.size(); ++n) {
    if (!fit.boundary[n].corner) continue;
    const int su = fit.boundary[n].i > 0 ? 1 : -1, sv = fit.boundary[n].k > 0 ? 1 : -1;
    double support = -1.0;
    for (const auto& p : deciding)
      if (su * p[0] >= 0.0 && sv * p[1] >= 0.0) support = std::max(support, 0.5 * (su * p[0] + sv * p[1]));
    fit.depth[n] = std::clamp(1.0 - support, 0.0, max_corner_depth);
  }
  for (std::size_t n = 0; n < fit.boundary.size(); ++n) {
    const BoundaryNode& b = fit.boundary[n];
    if (b.corner) continue;
    const Eigen::Vector2d at = fit.normalised(n);
    const int normal_axis = b.side % 2 == 0 ? 1 : 0;  // bottom/top: v; right/left: u
    const double outward = (b.side == 0 || b.side == 3) ? -1.0 : 1.0;
    const int along = 1 - normal_axis;
    const double band = b.side % 2 == 0 ? 1.0 / options.num_a : 1.0 / options.num_b;
    double envelope = -INFINITY;
    for (const auto& p : deciding)
      if (std::abs(p[along] - at[along]) <= band && outward * p[normal_axis] > 0.0)
        envelope = std::max(envelope, outward * p[normal_axis]);
    fit.depth[n] = std::clamp(1.0 - envelope, 0.0, max_side_depth);
  }

  const auto contain_all = [&]() {
    for (int attempt = 0; attempt < 4; ++attempt) {
      if (!push_out(fit, deciding)) {
        std::fill(fit.depth.begin(), fit.depth.end(), 0.0);
        return;
      }
      // the binned points decide almost always; check the rest and add any outside
      const std::vector<Eigen::Vector2d> outline = normalised_outline(fit);
      bool added = false;
      for (const auto& p : all)
        if (!polygon_contains(outline, p)) {
          deciding.push_back(p);
          added = true;
        }
      if (!added) return;
    }
    std::fill(fit.depth.begin(), fit.depth.end(), 0.0);
  };
  contain_all();

  // let the boundary out toward the box where the quadrilaterals are poor
  if (section_quality(fit.lattice()) < options.min_quality) {
    const std::vector<double> drawn = fit.depth;
    double good = 0.0, bad = 1.0;  // fractions of the drawn-in depths
    for (int step = 0; step < 10; ++step) {
      const double mid = 0.5 * (good + bad);
      for (std::size_t n = 0; n < drawn.size(); ++n) fit.depth[n] = mid * drawn[n];
      (section_quality(fit.lattice()) >= options.min_quality ? good : bad) = mid;
    }
    for (std::size_t n = 0; n < drawn.size(); ++n) fit.depth[n] = good * drawn[n];
    contain_all();
  }
  return fit.lattice();
}

}  // namespace myofem::cage
