#include "cage/cage_builder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cage/centreline_fit.hpp"
#include "cage/element_quality.hpp"
#include "cage/cage_locator.hpp"
#include "cage/lattice_push.hpp"
#include "cage/section_twist.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::cage {

namespace {

constexpr double level_window = 0.3;       // a level takes the points within this many level spacings
constexpr double end_margin_fraction = 0.01;  // of the length, beyond the surface's tips
constexpr double least_section_fraction = 0.2;  // a section's half-width at least this of the widest
constexpr int max_refits = 6;

/// Points the cage must hold: the vertices, and on a coarse surface the
/// centroids and edge midpoints of its larger triangles (so that the
/// triangles, not only their corners, stay inside).
std::vector<Eigen::Vector3d> held_points(const embed::TriangleMesh& surface, double large_edge) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(surface.num_vertices()));
  for (int v = 0; v < surface.num_vertices(); ++v) points.push_back(surface.vertices.row(v).transpose());
  for (int t = 0; t < surface.num_triangles(); ++t) {
    const Eigen::Vector3d a = surface.vertices.row(surface.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = surface.vertices.row(surface.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = surface.vertices.row(surface.triangles(t, 2)).transpose();
    if (std::max({(a - b).norm(), (b - c).norm(), (c - a).norm()}) <= large_edge) continue;
    points.push_back((a + b + c) / 3.0);
    points.push_back(0.5 * (a + b));
    points.push_back(0.5 * (b + c));
    points.push_back(0.5 * (c + a));
  }
  return points;
}

/// The levels' sections fitted around their points.
struct LevelFitter {
  std::vector<double> level_s;
  double spacing;
  std::vector<std::vector<Eigen::Vector2d>> points;  // per level
  double margin = 0.0;                               // fraction of a point's offset from the section's middle
  Eigen::Vector2d least_half = Eigen::Vector2d::Zero();
  int num_a, num_b;
  double min_quality;

  SectionLattice fit(int j) const {
    SectionFitOptions o;
    o.num_a = num_a;
    o.num_b = num_b;
    o.margin = margin;
    o.min_half_extent = least_half;
    o.min_quality = min_quality;
    return fit_section(points[static_cast<std::size_t>(j)], o);
  }
};

}  // namespace

Eigen::Vector3i default_bricks(double length, double major_width, double minor_width) {
  const double aspect = minor_width > 0.0 ? major_width / minor_width : 1.0;
  Eigen::Vector3i bricks;
  if (aspect >= 2.5) bricks.head<2>() << 3, 1;
  else if (aspect >= 1.6) bricks.head<2>() << 2, 1;
  else bricks.head<2>() << 2, 2;
  const double width = std::max(major_width, 1e-12);
  bricks[2] = std::clamp(static_cast<int>(std::lround(length / width)), 4, 8);
  return bricks;
}

Cage build_cage(const embed::TriangleMesh& surface, const std::string& file, const CageOptions& options) {
  MYOFEM_PROFILE_SCOPE("cage.build");
  Cage cage;
  cage.num_vertices = surface.num_vertices();
  cage.num_triangles = surface.num_triangles();

  const ClosedSurface closed = close_surface(surface, file);
  cage.surface_volume = closed.volume;
  cage.surface_area = closed.area;
  cage.num_holes = closed.num_holes;
  cage.warnings = closed.warnings;

  SweepFit sweep = [&] {
    MYOFEM_PROFILE_SCOPE("cage.centreline");
    return fit_sweep(closed, file);
  }();
  cage.frame = sweep.frame;

  // the shape's mean widths, for the default brick counts
  double area = 0.0, major = 0.0, minor = 0.0;
  for (const StationSection& s : sweep.sections) {
    area += s.area;
    major += s.area * s.major_width;
    minor += s.area * s.minor_width;
  }
  major /= std::max(area, 1e-300);
  minor /= std::max(area, 1e-300);

  // every held point in tube coordinates
  std::vector<Eigen::Vector3d> tube;
  std::vector<Eigen::Vector3d> points;
  double lo = INFINITY, hi = -INFINITY;
  {
    MYOFEM_PROFILE_SCOPE("cage.tube_coordinates");
    // triangles longer than a fifth of the section's width get inner points too
    points = held_points(surface, 0.2 * std::max(minor, 1e-12));
    tube.resize(points.size());
    for (std::size_t p = 0; p < points.size(); ++p) {
      tube[p] = cage.frame.to_tube(points[p]);
      lo = std::min(lo, tube[p][0]);
      hi = std::max(hi, tube[p][0]);
    }
  }
  cage.surface_length = hi - lo;
  const double end_margin = end_margin_fraction * (hi - lo) + 1e-9 * std::max(1.0, std::abs(hi));
  lo -= end_margin;
  hi += end_margin;
  cage.length = hi - lo;
  cage.bricks = options.bricks ? *options.bricks : default_bricks(cage.length, major, minor);
  const int num_levels = 2 * cage.bricks[2] + 1;

  // the levels and the points near each
  LevelFitter fitter;
  fitter.num_a = cage.bricks[0];
  fitter.num_b = cage.bricks[1];
  fitter.min_quality = options.min_section_quality;
  fitter.spacing = (hi - lo) / (num_levels - 1);
  fitter.points.resize(num_levels);
  for (int j = 0; j < num_levels; ++j) fitter.level_s.push_back(lo + j * fitter.spacing);
  // the section of the surface at each level (where its edges cross the
  // level's normal plane), and the held points near it
  for (std::size_t p = 0; p < tube.size(); ++p) {
    const double at = (tube[p][0] - lo) / fitter.spacing;
    const int first = std::max(0, static_cast<int>(std::ceil(at - level_window)));
    const int last = std::min(num_levels - 1, static_cast<int>(std::floor(at + level_window)));
    for (int j = first; j <= last; ++j) fitter.points[j].emplace_back(tube[p][1], tube[p][2]);
  }
  for (int t = 0; t < surface.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = surface.triangles(t, k), b = surface.triangles(t, (k + 1) % 3);
      if (a > b) continue;  // each edge once (twice where the surface is open)
      const Eigen::Vector3d& ta = tube[static_cast<std::size_t>(a)];
      const Eigen::Vector3d& tb = tube[static_cast<std::size_t>(b)];
      const double sa = (std::min(ta[0], tb[0]) - lo) / fitter.spacing, sb = (std::max(ta[0], tb[0]) - lo) / fitter.spacing;
      for (int j = std::max(0, static_cast<int>(std::ceil(sa))); j <= std::min(num_levels - 1, static_cast<int>(std::floor(sb))); ++j) {
        if (!(tb[0] != ta[0])) continue;
        const double f = (fitter.level_s[j] - ta[0]) / (tb[0] - ta[0]);
        fitter.points[j].push_back((1.0 - f) * ta.tail<2>() + f * tb.tail<2>());
      }
    }
  // the sections' turn about the centreline: the levels' points, and all
  // the held points' tube coordinates, in the twisted frame
  {
    std::vector<SectionOrientation> orientation;
    for (int j = 0; j < num_levels; ++j) orientation.push_back(section_orientation(fitter.points[j]));
    const std::vector<double> phi = smooth_twist(orientation);
    const auto rotate = [](const Eigen::Vector2d& ab, double angle) {
      const double c = std::cos(angle), s = std::sin(angle);
      return Eigen::Vector2d(c * ab[0] + s * ab[1], -s * ab[0] + c * ab[1]);
    };
    for (int j = 0; j < num_levels; ++j)
      for (auto& p : fitter.points[j]) p = rotate(p, phi[j]);
    const std::vector<double> level_s = fitter.level_s;
    const auto twist = [level_s, phi](double at) {
      if (at <= level_s.front()) return phi.front();
      if (at >= level_s.back()) return phi.back();
      const std::size_t j = static_cast<std::size_t>(std::upper_bound(level_s.begin(), level_s.end(), at) - level_s.begin()) - 1;
      const double f = (at - level_s[j]) / (level_s[j + 1] - level_s[j]);
      return (1.0 - f) * phi[j] + f * phi[j + 1];
    };
    cage.frame = cage.frame.twisted(twist);
    for (auto& t : tube) t.tail<2>() = rotate(t.tail<2>(), twist(t[0]));
  }

  // the least section from the points' extents
  Eigen::Vector2d widest = Eigen::Vector2d::Zero();
  for (int j = 0; j < num_levels; ++j) {
    Eigen::Vector2d l = Eigen::Vector2d::Constant(INFINITY), u = -l;
    for (const auto& p : fitter.points[j]) {
      l = l.cwiseMin(p);
      u = u.cwiseMax(p);
    }
    if (!fitter.points[j].empty()) widest = widest.cwiseMax(0.5 * (u - l));
  }
  fitter.least_half = least_section_fraction * widest;
  fitter.margin = options.margin_fraction;

  cage.lattice.num_a = cage.bricks[0];
  cage.lattice.num_b = cage.bricks[1];
  cage.lattice.num_c = cage.bricks[2];
  cage.lattice.level_s = fitter.level_s;
  {
    MYOFEM_PROFILE_SCOPE("cage.sections");
    for (int j = 0; j < num_levels; ++j) cage.lattice.levels.push_back(fitter.fit(j));
  }

  // locate every held point; let the cage out where some lie outside
  std::vector<std::size_t> to_check(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) to_check[p] = p;
  for (int round = 0;; ++round) {
    cage.mesh = cage_mesh(cage.lattice, cage.frame);
    MYOFEM_PROFILE_SCOPE("cage.containment");
    const CageLocator locator(cage.mesh, cage.lattice);
    std::vector<OutsidePoint> outside;
    std::vector<std::size_t> outside_index;
    for (std::size_t p : to_check) {
      const CageLocator::Location at = locator.locate(points[p], tube[p]);
      if (!at.inside) {
        outside.push_back({at.element, at.xi, at.distance});
        outside_index.push_back(p);
      }
    }
    if (outside.empty()) {
      if (to_check.size() == points.size()) break;
      // the pushes only let the cage out, but check every point once more
      to_check.resize(points.size());
      for (std::size_t p = 0; p < points.size(); ++p) to_check[p] = p;
      continue;
    }
    if (round >= max_refits) {
      cage.num_outside = static_cast<int>(outside.size());
      break;
    }
    ++cage.num_refits;
    push_lattice_out(cage.lattice, outside);
    to_check = outside_index;
  }

  const MeshQuality quality = mesh_quality(cage.mesh);
  cage.cage_volume = quality.volume;
  cage.worst_scaled_jacobian = quality.min_scaled_jacobian;
  cage.min_jacobian = quality.min_determinant;
  if (!(quality.min_determinant > 0.0)) {
    std::ostringstream why;
    why << "cannot cage " << file << ": element " << quality.worst_element + 1
        << " of the cage inverts (the surface bends more sharply than its sections are wide; try more bricks along it "
           "with --bricks)";
    throw SolverError(why.str());
  }
  if (cage.num_outside > 0) {
    std::ostringstream note;
    note << file << ": " << cage.num_outside << " vertices stay outside the cage after " << max_refits
         << " refits; the embedding extrapolates them";
    cage.warnings.push_back(note.str());
  }
  // the line of action: from the insertion's end of the centreline to the origin's
  const Eigen::Vector3d chord = cage.frame.centreline().position(hi) - cage.frame.centreline().position(lo);
  cage.origin_direction = chord.normalized();
  cage.insertion_direction = -cage.origin_direction;
  return cage;
}

}  // namespace myofem::cage
