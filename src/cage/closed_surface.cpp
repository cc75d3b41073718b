#include "cage/closed_surface.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cage/consistent_orientation.hpp"
#include "cage/surface_holes.hpp"
#include "cage/vertex_welding.hpp"
#include "util/errors.hpp"

namespace myofem::cage {

namespace {

/// Welding tolerance relative to the surface's bounding-box diagonal: far
/// below any real feature, above the rounding of a float-precision export.
constexpr double relative_weld_tolerance = 1e-7;

double signed_volume(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles,
                     const std::vector<int>& rows, const Eigen::Vector3d& origin) {
  double volume = 0.0;
  for (int t : rows) {
    const Eigen::Vector3d a = vertices.row(triangles(t, 0)).transpose() - origin;
    const Eigen::Vector3d b = vertices.row(triangles(t, 1)).transpose() - origin;
    const Eigen::Vector3d c = vertices.row(triangles(t, 2)).transpose() - origin;
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

std::string percent(double fraction) {
  std::ostringstream text;
  text.precision(fraction < 0.001 ? 1 : 3);
  text << 100.0 * fraction << "%";
  return text.str();
}

std::string length(double cm) {
  std::ostringstream text;
  text.precision(3);
  text << cm << " cm";
  return text.str();
}

}  // namespace

ClosedSurface close_surface(const embed::TriangleMesh& surface, const std::string& file) {
  if (surface.num_triangles() == 0) throw InputError(file, 0, "the surface has no triangles");
  if (!surface.vertices.allFinite()) throw InputError(file, 0, "the surface has a vertex that is not a finite number");
  const double diagonal = (surface.vertices.colwise().maxCoeff() - surface.vertices.colwise().minCoeff()).norm();
  if (!(diagonal > 0.0)) throw InputError(file, 0, "the surface encloses no volume: all its vertices coincide");

  ClosedSurface out;
  WeldedSurface welded = weld_vertices(surface.vertices, surface.triangles, relative_weld_tolerance * diagonal);
  if (welded.triangles.rows() == 0)
    throw InputError(file, 0, "the surface encloses no volume: every triangle is degenerate");
  out.num_merged_vertices = welded.num_merged_vertices;
  out.vertices = std::move(welded.vertices);
  out.triangles = std::move(welded.triangles);

  const Orientation orientation = orient_consistently(out.triangles, static_cast<int>(out.vertices.rows()));
  out.num_flipped = orientation.num_flipped;
  out.num_pieces = orientation.num_pieces;

  // each piece faces out when the volume it encloses (its holes closed) is positive
  {
    std::vector<std::vector<int>> rows(orientation.num_pieces);
    for (Eigen::Index t = 0; t < out.triangles.rows(); ++t) rows[orientation.piece[t]].push_back(static_cast<int>(t));
    const std::vector<Hole> holes = find_holes(out.vertices, out.triangles);
    embed::SurfaceVertices with_apexes = out.vertices;
    const embed::SurfaceTriangles fans = close_holes(with_apexes, holes);
    // a hole belongs to the piece of a triangle on its loop
    std::vector<int> piece_of_vertex(out.vertices.rows(), -1);
    for (Eigen::Index t = 0; t < out.triangles.rows(); ++t)
      for (int k = 0; k < 3; ++k) piece_of_vertex[out.triangles(t, k)] = orientation.piece[t];
    std::vector<double> volume(orientation.num_pieces, 0.0);
    const Eigen::Vector3d origin = out.vertices.colwise().mean().transpose();
    for (int p = 0; p < orientation.num_pieces; ++p) volume[p] = signed_volume(out.vertices, out.triangles, rows[p], origin);
    Eigen::Index fan = 0;
    for (const Hole& h : holes) {
      std::vector<int> fan_rows;
      for (std::size_t i = 0; i < h.loop.size(); ++i) fan_rows.push_back(static_cast<int>(fan++));
      const int piece = piece_of_vertex[h.loop.front()];
      if (piece >= 0) volume[piece] += signed_volume(with_apexes, fans, fan_rows, origin);
    }
    for (int p = 0; p < orientation.num_pieces; ++p)
      if (volume[p] < 0.0) {
        flip_piece(out.triangles, orientation, p);
        out.num_flipped += static_cast<int>(rows[p].size());
      }
  }

  // the holes of the outward surface, and their fans
  const std::vector<Hole> holes = find_holes(out.vertices, out.triangles);
  out.num_holes = static_cast<int>(holes.size());
  double widest = 0.0;
  for (const Hole& h : holes) {
    out.num_boundary_edges += static_cast<int>(h.loop.size());
    out.hole_area += h.area;
    widest = std::max(widest, h.diameter);
  }
  const Eigen::Index num_welded = out.vertices.rows();
  out.hole_fans = close_holes(out.vertices, holes);

  for (Eigen::Index t = 0; t < out.triangles.rows(); ++t)
    out.area += 0.5 * (out.vertices.row(out.triangles(t, 1)) - out.vertices.row(out.triangles(t, 0)))
                          .cross(out.vertices.row(out.triangles(t, 2)) - out.vertices.row(out.triangles(t, 0)))
                          .norm();
  out.axes = principal_axes(out.vertices.topRows(num_welded), out.triangles);

  // the surface's thickness: its extent along the least principal axis
  const Eigen::VectorXd across = out.vertices.topRows(num_welded) * out.axes.axes.col(2);
  const double thickness = across.maxCoeff() - across.minCoeff();

  // refusals: a surface with large openings, or none of any volume
  const double hole_fraction = out.hole_area / (out.area + out.hole_area);
  if (out.num_holes > 0 && (hole_fraction > max_hole_area_fraction || widest > max_hole_width_fraction * thickness)) {
    std::ostringstream why;
    why << "the surface is open and encloses no volume (a sheet or an open tube?): " << out.num_holes
        << (out.num_holes == 1 ? " hole" : " holes") << " of " << out.num_boundary_edges
        << " boundary edges, the widest " << length(widest) << " across, " << percent(hole_fraction)
        << " of its area; close it before caging";
    throw InputError(file, 0, why.str());
  }

  embed::SurfaceTriangles all(out.triangles.rows() + out.hole_fans.rows(), 3);
  all << out.triangles, out.hole_fans;
  const Eigen::Vector3d origin = out.axes.centre;
  std::vector<int> every(static_cast<std::size_t>(all.rows()));
  for (std::size_t t = 0; t < every.size(); ++t) every[t] = static_cast<int>(t);
  out.volume = signed_volume(out.vertices, all, every, origin);
  // a closed sphere has V = A d / 6 (d its diameter); a double-sided sheet none
  if (!(out.volume > 1e-3 * out.area * std::max(thickness, 1e-12 * diagonal)))
    throw InputError(file, 0, "the surface encloses no volume (a double-sided sheet or a flat surface?)");
  out.winding = std::make_shared<const WindingNumber>(out.vertices, all);

  if (out.num_holes > 0) {
    std::ostringstream note;
    note << file << ": the surface has " << out.num_holes << (out.num_holes == 1 ? " small hole" : " small holes")
         << " (" << out.num_boundary_edges << " boundary edges, " << percent(hole_fraction)
         << " of its area); the inside test closes " << (out.num_holes == 1 ? "it" : "them");
    out.warnings.push_back(note.str());
  }
  return out;
}

}  // namespace myofem::cage
