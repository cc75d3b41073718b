#include "cage/cage_builder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cage/cage_containment.hpp"
#include "cage/centreline_fit.hpp"
#include "cage/element_quality.hpp"
#include "cage/level_points.hpp"
#include "cage/section_twist.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"
#include "util/progress.hpp"

namespace myofem::cage {

namespace {

constexpr double level_window = 0.3;       // a level takes the points within this many level spacings
constexpr double end_margin_fraction = 0.01;  // of the length, beyond the surface's tips
constexpr double least_section_fraction = 0.2;  // a section's half-width at least this of the widest
constexpr double max_taper_slope = 1.0;  // the outline's slope along s, at most (45 degrees)
constexpr int max_pushes = 12;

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

Cage build_cage(const embed::TriangleMesh& placed, const std::string& file, const CageOptions& options) {
  MYOFEM_PROFILE_SCOPE("cage.build");
  Cage cage;
  cage.num_vertices = placed.num_vertices();
  cage.num_triangles = placed.num_triangles();
  // work about the surface's own centre, where the numbers are as precise as
  // its size allows (a muscle far from its file's origin: BodyParts3D's are
  // 100 cm out); the cage is moved back at the end
  embed::TriangleMesh surface = placed;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  if (surface.num_vertices() > 0 && surface.vertices.allFinite()) {
    offset = 0.5 * (surface.vertices.colwise().minCoeff() + surface.vertices.colwise().maxCoeff()).transpose();
    surface.vertices.rowwise() -= offset.transpose();
  }

  // 1. the surface, closed
  const ClosedSurface closed = close_surface(surface, file);
  cage.surface_volume = closed.volume;
  cage.surface_area = closed.area;
  cage.num_holes = closed.num_holes;
  cage.warnings = closed.warnings;
  progress::add_steps(1);  // `cage`'s progress counts four steps: closed, centreline, sections, mesh

  // 2. the centreline and its rotation-minimising frame
  const SweepFit sweep = [&] {
    MYOFEM_PROFILE_SCOPE("cage.centreline");
    return fit_sweep(closed, file);
  }();
  progress::add_steps(1);
  // overlapping shells: the volume of their union, not the sum
  cage.surface_volume *= sweep.union_fraction;
  double area = 0.0, major = 0.0, minor = 0.0;  // the mean section widths
  for (const StationSection& s : sweep.sections) {
    area += s.area;
    major += s.area * s.major_width;
    minor += s.area * s.minor_width;
  }
  major /= std::max(area, 1e-300);
  minor /= std::max(area, 1e-300);

  // 3. every held point in tube coordinates; the cage's extent along s
  // (triangles longer than a fifth of the section's width get inner points)
  const std::vector<Eigen::Vector3d> points = held_points(surface, 0.2 * std::max(minor, 1e-12));
  std::vector<Eigen::Vector3d> tube(points.size());
  double lo = INFINITY, hi = -INFINITY;
  {
    MYOFEM_PROFILE_SCOPE("cage.tube_coordinates");
    for (std::size_t p = 0; p < points.size(); ++p) {
      tube[p] = sweep.frame.to_tube(points[p]);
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

  // 4. each level's points, turned with the sections' twist, and its section
  LevelPoints levels = level_points(tube, surface.triangles, lo, hi, num_levels, level_window);
  std::vector<SectionOrientation> orientation;
  for (const auto& section : levels.sections) orientation.push_back(section_orientation(section));
  const std::vector<double> phi = smooth_twist(orientation);
  for (int j = 0; j < num_levels; ++j)
    for (auto& p : levels.points[j]) p = in_turned_frame(p, phi[j]);
  const std::function<double(double)> twist = twist_between_levels(levels.level_s, phi);
  cage.frame = sweep.frame.twisted(twist);
  for (auto& t : tube) t.tail<2>() = in_turned_frame(t.tail<2>(), twist(t[0]));

  cage.lattice.num_a = cage.bricks[0];
  cage.lattice.num_b = cage.bricks[1];
  cage.lattice.num_c = cage.bricks[2];
  cage.lattice.level_s = levels.level_s;
  {
    MYOFEM_PROFILE_SCOPE("cage.sections");
    SectionFitOptions fit;
    fit.num_a = cage.bricks[0];
    fit.num_b = cage.bricks[1];
    fit.margin = options.margin_fraction;
    fit.min_quality = options.min_section_quality;
    const std::vector<Eigen::Vector2d> least = least_half_extents(levels, least_section_fraction, max_taper_slope);
    for (int j = 0; j < num_levels; ++j) {
      fit.min_half_extent = least[j];
      cage.lattice.levels.push_back(fit_section(levels.points[j], fit));
    }
  }
  progress::add_steps(1);

  // 5. the mesh, holding every point
  Containment held = hold_points(cage.lattice, cage.frame, points, tube, max_pushes);
  cage.mesh = std::move(held.mesh);
  cage.num_outside = held.num_outside;
  cage.num_pushes = held.num_pushes;
  progress::add_steps(1);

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
    note << file << ": " << cage.num_outside << (cage.num_outside == 1 ? " point stays" : " points stay")
         << " outside the cage after " << max_pushes << " pushes; the embedding extrapolates them";
    cage.warnings.push_back(note.str());
  }
  // the line of action: from the insertion's end of the centreline to the origin's
  const Eigen::Vector3d chord = cage.frame.centreline().position(hi) - cage.frame.centreline().position(lo);
  cage.origin_direction = chord.normalized();
  cage.insertion_direction = -cage.origin_direction;
  // back where the surface is
  cage.mesh.nodes.rowwise() += offset.transpose();
  cage.frame = cage.frame.translated(offset);
  return cage;
}

}  // namespace myofem::cage
