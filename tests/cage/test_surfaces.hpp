#pragma once
// Procedural muscle surfaces with known geometry for the cage tests: closed
// tubes swept along a path with an elliptic section of varying size and
// turn, ending in a tip at each end, wound counter-clockwise seen from
// outside.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <fstream>
#include <string>

#include "embed/surface_mesh.hpp"

namespace myofem::testing {

/// A section of the tube at parameter t in [0, 1]: semi-axes along the
/// frame's first and second normal, turned by `angle` about the tangent.
struct TubeSection {
  double half_a;
  double half_b;
  double angle = 0.0;  ///< rad
};

/// A closed tube: `rings` rings of `around` points at t = 1/(rings+1) ..
/// rings/(rings+1), tips at t = 0 and 1. The first normal is `normal_hint`
/// made normal to the path's tangent.
inline embed::TriangleMesh tube_surface(const std::function<Eigen::Vector3d(double)>& path,
                                        const std::function<TubeSection(double)>& section, int rings, int around,
                                        const Eigen::Vector3d& normal_hint) {
  embed::TriangleMesh mesh;
  mesh.name = "tube";
  mesh.vertices.resize(rings * around + 2, 3);
  const double h = 1e-5;
  for (int r = 0; r < rings; ++r) {
    const double t = (r + 1.0) / (rings + 1.0);
    const Eigen::Vector3d c = path(t);
    const Eigen::Vector3d tangent = (path(t + h) - path(t - h)).normalized();
    const Eigen::Vector3d n1 = (normal_hint - normal_hint.dot(tangent) * tangent).normalized();
    const Eigen::Vector3d n2 = tangent.cross(n1);
    const TubeSection s = section(t);
    for (int k = 0; k < around; ++k) {
      const double phi = 2.0 * M_PI * k / around;
      const double x = s.half_a * std::cos(phi), y = s.half_b * std::sin(phi);
      const double ca = std::cos(s.angle), sa = std::sin(s.angle);
      mesh.vertices.row(r * around + k) = (c + (ca * x - sa * y) * n1 + (sa * x + ca * y) * n2).transpose();
    }
  }
  const int first_tip = rings * around, last_tip = first_tip + 1;
  mesh.vertices.row(first_tip) = path(0.0).transpose();
  mesh.vertices.row(last_tip) = path(1.0).transpose();
  mesh.triangles.resize(2 * around * (rings - 1) + 2 * around, 3);
  int row = 0;
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < around; ++k) {
      const int a = r * around + k, b = r * around + (k + 1) % around;
      const int c = (r + 1) * around + (k + 1) % around, d = (r + 1) * around + k;
      mesh.triangles.row(row++) << a, b, c;
      mesh.triangles.row(row++) << a, c, d;
    }
  for (int k = 0; k < around; ++k) {
    const int b = (k + 1) % around;
    mesh.triangles.row(row++) << first_tip, b, k;
    mesh.triangles.row(row++) << last_tip, (rings - 1) * around + k, (rings - 1) * around + b;
  }
  return mesh;
}

/// A straight spindle along z from 0 to `length`, radius R sin(pi t):
/// enclosed volume pi R^2 L / 2.
inline embed::TriangleMesh spindle(double length = 6.0, double radius = 1.0, int rings = 60, int around = 48) {
  return tube_surface([=](double t) { return Eigen::Vector3d(0.0, 0.0, length * t); },
                      [=](double t) {
                        const double r = radius * std::sin(M_PI * t);
                        return TubeSection{r, r};
                      },
                      rings, around, Eigen::Vector3d::UnitX());
}

/// A spindle bent along a circular arc of radius `bend` (centre at the
/// origin, in the x-y plane), over `arc` radians from the +x axis.
inline embed::TriangleMesh banana(double bend = 6.0, double arc = M_PI / 2.0, double radius = 1.0, int rings = 60,
                                  int around = 40) {
  return tube_surface([=](double t) { return Eigen::Vector3d(bend * std::cos(arc * t), bend * std::sin(arc * t), 0.0); },
                      [=](double t) {
                        const double r = radius * std::pow(std::sin(M_PI * t), 0.7);
                        return TubeSection{r, r};
                      },
                      rings, around, Eigen::Vector3d::UnitZ());
}

/// A straight tube along z with an elliptic section (semi-axes 1.6 x 0.5
/// times a spindle profile) that turns by `twist` radians from end to end.
inline embed::TriangleMesh twisted_ellipse(double twist = M_PI / 2.0, double length = 10.0, int rings = 80,
                                           int around = 48) {
  return tube_surface([=](double t) { return Eigen::Vector3d(0.0, 0.0, length * t); },
                      [=](double t) {
                        const double profile = std::pow(std::sin(M_PI * t), 0.5);
                        return TubeSection{1.6 * profile, 0.5 * profile, twist * t};
                      },
                      rings, around, Eigen::Vector3d::UnitX());
}

/// A flat, fan-shaped muscle along y: 0.5 cm wide at its insertion (t = 0),
/// spreading to `width` at its origin, 0.8 cm thick in the middle, thinner
/// toward the edges of the fan (an elliptic section).
inline embed::TriangleMesh flat_fan(double width = 7.0, double length = 8.0, int rings = 60, int around = 48) {
  return tube_surface([=](double t) { return Eigen::Vector3d(0.0, length * t, 0.0); },
                      [=](double t) {
                        const double ends = std::pow(std::sin(M_PI * t), 0.35);
                        return TubeSection{(0.25 + 0.5 * width * t) * ends, 0.4 * ends};
                      },
                      rings, around, Eigen::Vector3d::UnitX());
}

/// The mesh written as OBJ (vertices at full precision).
inline void write_obj(const embed::TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    out << "v " << mesh.vertices(v, 0) << " " << mesh.vertices(v, 1) << " " << mesh.vertices(v, 2) << "\n";
  for (int t = 0; t < mesh.num_triangles(); ++t)
    out << "f " << mesh.triangles(t, 0) + 1 << " " << mesh.triangles(t, 1) + 1 << " " << mesh.triangles(t, 2) + 1 << "\n";
}

}  // namespace myofem::testing
