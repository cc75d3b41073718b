#include "cage/centreline_fit.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "cage/polynomial_fit.hpp"
#include "cage/section_sampling.hpp"
#include "util/errors.hpp"

namespace myofem::cage {

namespace {

constexpr int num_slices = 20;        // sections per pass along the muscle
constexpr int num_curve_points = 65;  // polyline points of each centreline
constexpr int num_refinements = 2;    // passes normal to the curve after the first
constexpr int max_vertices_for_range = 6000;
constexpr double window_growth = 1.3;  // a curve-normal window's half-size over the previous section's extent
constexpr double max_bend = 0.4;        // the largest curvature x section radius a centreline may have

struct Sample {
  double s;                 ///< where along the curve (or axis) it was taken
  Eigen::Vector3d centroid;
  double area;
  Eigen::Vector3d major_axis;
  double lambda_max, lambda_min;
  double radius;
  double major_extent, minor_extent;  ///< cm, from the centroid
  int num_cells, covered_cells;
};

Sample sample_from(const SectionMoments& m, const PlaneGrid& grid, double s) {
  Sample out;
  out.s = s;
  out.centroid = grid.origin + m.centroid[0] * grid.u + m.centroid[1] * grid.v;
  out.area = m.area;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(m.covariance);
  out.major_axis = (m.major_axis[0] * grid.u + m.major_axis[1] * grid.v).normalized();
  out.lambda_max = std::max(solver.eigenvalues()[1], 0.0);
  out.lambda_min = std::max(solver.eigenvalues()[0], 0.0);
  out.radius = m.radius;
  out.major_extent = m.major_extent;
  out.minor_extent = m.minor_extent;
  out.num_cells = m.num_cells;
  out.covered_cells = m.covered_cells;
  return out;
}

/// Sub-sample of the surface's own vertices (not the hole apexes), every k-th.
std::vector<Eigen::Vector3d> some_vertices(const ClosedSurface& surface) {
  const Eigen::Index n = surface.vertices.rows() - static_cast<Eigen::Index>(surface.num_holes);
  const Eigen::Index step = std::max<Eigen::Index>(1, n / max_vertices_for_range);
  std::vector<Eigen::Vector3d> out;
  for (Eigen::Index v = 0; v < n; v += step) out.push_back(surface.vertices.row(v).transpose());
  return out;
}

/// A polyline through `fit` at num_curve_points values of its variable over [lo, hi].
Centreline curve_of(const std::function<Eigen::Vector3d(double)>& at, double lo, double hi) {
  Eigen::Matrix<double, Eigen::Dynamic, 3> points(num_curve_points, 3);
  for (int i = 0; i < num_curve_points; ++i)
    points.row(i) = at(lo + (hi - lo) * i / (num_curve_points - 1)).transpose();
  return Centreline(points);
}

/// The cell of a pass's grids: six across the thinner sections, sixteen
/// across the widest (so a flat muscle is sampled across its thickness), at
/// most 160 across the widest. One size per pass, so that a station's grid
/// does not jump with its neighbours' extents.
double cell_for(double widest, double thinnest) {
  return std::clamp(thinnest / 6.0, widest / 160.0, widest / 16.0);
}

/// Pass 1: slices normal to the principal axis, each grid anchored on the axis.
std::vector<Sample> axial_samples(const ClosedSurface& surface, const std::vector<Eigen::Vector3d>& vertices) {
  const Eigen::Vector3d centre = surface.axes.centre;
  const Eigen::Vector3d e1 = surface.axes.axes.col(0), e2 = surface.axes.axes.col(1), e3 = surface.axes.axes.col(2);
  double lo = INFINITY, hi = -INFINITY;
  Eigen::Vector2d lower = Eigen::Vector2d::Constant(INFINITY), upper = -lower;
  for (const auto& v : vertices) {
    const Eigen::Vector3d d = v - centre;
    lo = std::min(lo, d.dot(e1));
    hi = std::max(hi, d.dot(e1));
    lower = lower.cwiseMin(Eigen::Vector2d(d.dot(e2), d.dot(e3)));
    upper = upper.cwiseMax(Eigen::Vector2d(d.dot(e2), d.dot(e3)));
  }
  // e3 is the surface's thinnest direction: its sections are about that thick
  const double cell = cell_for((upper - lower)[0], 0.5 * (upper - lower)[1]);
  const double spacing = (hi - lo) / num_slices;
  std::vector<Sample> samples;
  for (int k = 0; k < num_slices; ++k) {
    const double t = lo + (k + 0.5) * spacing;
    // the window: what the vertices within a spacing of the plane span, about the axis
    Eigen::Vector2d half = Eigen::Vector2d::Zero();
    bool any = false;
    for (const auto& v : vertices) {
      const Eigen::Vector3d d = v - centre;
      if (std::abs(d.dot(e1) - t) > spacing) continue;
      half = half.cwiseMax(Eigen::Vector2d(std::abs(d.dot(e2)), std::abs(d.dot(e3))));
      any = true;
    }
    if (!any) continue;
    const PlaneGrid grid = anchored_grid(centre + t * e1, e2, e3, 1.05 * half + Eigen::Vector2d::Constant(cell), cell);
    const SectionMoments m = section_moments(inside_cells(*surface.winding, grid), grid);
    if (m.num_cells > 0) samples.push_back(sample_from(m, grid, t));
  }
  return samples;
}

/// Passes 2..: slices normal to `frame`'s centreline at stations over
/// [lo, hi], each window a rectangle about the curve along the previous
/// pass's sections' principal direction there, as large as their extents
/// there, both interpolated along the curve (so a flat section gets cells
/// fine enough for its thickness, and neighbouring stations' windows differ
/// as little as their sections do).
std::vector<Sample> normal_samples(const ClosedSurface& surface, const SweepFrame& frame, double lo, double hi,
                                   const std::vector<Sample>& previous) {
  const double spacing = (hi - lo) / num_slices;
  std::vector<double> previous_s, previous_offset;
  double widest = 0.0;
  std::vector<double> thickness;
  for (const Sample& p : previous) {
    previous_s.push_back(frame.centreline().project(p.centroid).s);
    previous_offset.push_back((p.centroid - frame.centreline().position(previous_s.back())).norm());
    widest = std::max(widest, 2.0 * (p.major_extent + previous_offset.back()));
    thickness.push_back(2.0 * p.minor_extent);
  }
  std::nth_element(thickness.begin(), thickness.begin() + thickness.size() / 2, thickness.end());
  const double cell = cell_for(widest, thickness[thickness.size() / 2]);
  std::vector<Sample> samples;
  for (int k = 0; k < num_slices; ++k) {
    const double s = lo + (k + 0.5) * spacing;
    const Eigen::Vector3d origin = frame.centreline().position(s), tangent = frame.centreline().tangent(s);
    // the previous sections' direction and extents here: weighted by their
    // nearness along the curve, directions aligned (a direction has no sign)
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    double major = 0.0, minor = 0.0, total = 0.0;
    for (std::size_t i = 0; i < previous.size(); ++i) {
      const double x = (previous_s[i] - s) / spacing, w = std::exp(-x * x);
      Eigen::Vector3d a = previous[i].major_axis - previous[i].major_axis.dot(tangent) * tangent;
      if (axis.dot(a) < 0.0) a = -a;
      axis += w * a;
      major += w * (previous[i].major_extent + previous_offset[i]);
      minor += w * (previous[i].minor_extent + previous_offset[i]);
      total += w;
    }
    if (!(total > 1e-12)) continue;
    major /= total;
    minor /= total;
    Eigen::Vector3d u = axis, unused;
    if (!(u.norm() > 1e-9 * total)) frame.normals(s, u, unused);
    u.normalize();
    const Eigen::Vector3d v = tangent.cross(u);
    const Eigen::Vector2d half(window_growth * major + 0.1 * widest, window_growth * minor + 0.1 * widest);
    const PlaneGrid grid = anchored_grid(origin, u, v, half, cell);
    const std::vector<char> part = connected_part(inside_cells(*surface.winding, grid), grid, Eigen::Vector2d::Zero());
    const SectionMoments m = section_moments(part, grid);
    if (m.num_cells > 0) samples.push_back(sample_from(m, grid, s));
  }
  return samples;
}

/// Whether the curve's curvature times the local section radius stays at
/// most max_bend everywhere: beyond, the bricks on the inside of the bend
/// would fold.
bool bends_gently(const Centreline& curve, const std::vector<Sample>& samples) {
  const double scale = curve.length() / (samples.back().s - samples.front().s + 1e-300);
  for (int i = 1; i + 1 < curve.num_points(); ++i) {
    const double ds = curve.arc_length(i + 1) - curve.arc_length(i - 1);
    const double curvature = (curve.vertex_tangent(i + 1) - curve.vertex_tangent(i - 1)).norm() / ds;
    // the station nearest this point (the samples' s is along the previous curve)
    const double s = samples.front().s + curve.arc_length(i) / scale;
    const auto nearest = std::min_element(samples.begin(), samples.end(), [s](const Sample& a, const Sample& b) {
      return std::abs(a.s - s) < std::abs(b.s - s);
    });
    if (curvature * nearest->radius > max_bend) return false;
  }
  return true;
}

/// e2 made normal to the curve's start, or e3 where e2 runs along it.
Eigen::Vector3d first_normal(const Centreline& curve, const Eigen::Vector3d& e2, const Eigen::Vector3d& e3) {
  return std::abs(curve.vertex_tangent(0).dot(e2)) < 0.9 ? e2 : e3;
}

void range_along(const Centreline& curve, const std::vector<Eigen::Vector3d>& vertices, double& lo, double& hi) {
  lo = INFINITY;
  hi = -INFINITY;
  for (const auto& v : vertices) {
    const double s = curve.project(v).s;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
}

}  // namespace

SweepFit fit_sweep(const ClosedSurface& surface, const std::string& file, int max_degree) {
  const std::vector<Eigen::Vector3d> vertices = some_vertices(surface);
  // the range along each curve from every vertex (a subsample might miss a tip)
  std::vector<Eigen::Vector3d> every;
  for (Eigen::Index v = 0; v + surface.num_holes < surface.vertices.rows(); ++v) every.push_back(surface.vertices.row(v).transpose());
  const Eigen::Vector3d centre = surface.axes.centre;
  const Eigen::Vector3d e1 = surface.axes.axes.col(0), e2 = surface.axes.axes.col(1), e3 = surface.axes.axes.col(2);

  // 1. along the principal axis
  std::vector<Sample> samples = axial_samples(surface, vertices);
  if (samples.empty())
    throw InputError(file, 0, "the surface encloses no volume: no cross-section has a point inside it");
  Centreline curve;
  double largest_radius = 0.0;
  {
    std::vector<double> x, w;
    Eigen::MatrixXd values(samples.size(), 2);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const Eigen::Vector3d d = samples[k].centroid - centre;
      x.push_back(samples[k].s);
      w.push_back(samples[k].area);
      values.row(static_cast<Eigen::Index>(k)) << d.dot(e2), d.dot(e3);
      largest_radius = std::max(largest_radius, samples[k].radius);
    }
    const PolynomialFit fit(x, values, w, std::min(max_degree, 3));
    double lo = x.front(), hi = x.back();
    if (hi - lo < 1e-9 * largest_radius) {  // one slice only: a short straight piece
      lo -= 0.5 * largest_radius;
      hi += 0.5 * largest_radius;
    }
    curve = curve_of(
        [&](double t) {
          const Eigen::RowVectorXd f = fit(t);
          return Eigen::Vector3d(centre + t * e1 + f[0] * e2 + f[1] * e3);
        },
        lo, hi);
  }

  // 2. normal to the curve, twice
  for (int pass = 0; pass < num_refinements; ++pass) {
    const SweepFrame frame(curve, first_normal(curve, e2, e3));
    double lo, hi;
    range_along(curve, every, lo, hi);
    std::vector<Sample> next = normal_samples(surface, frame, lo, hi, samples);
    if (next.size() < 2) break;  // keep the axial curve
    samples = std::move(next);
    std::vector<double> x, w;
    Eigen::MatrixXd values(samples.size(), 3);
    double radius = 0.0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      x.push_back(samples[k].s);
      w.push_back(samples[k].area);
      values.row(static_cast<Eigen::Index>(k)) = samples[k].centroid.transpose();
      radius = std::max(radius, samples[k].radius);
    }
    largest_radius = radius;
    // the highest degree whose curve bends gently enough for its sections
    for (int degree = std::min(max_degree, 4); degree >= 1; --degree) {
      const PolynomialFit fit(x, values, w, degree);
      curve = curve_of([&](double s) { return Eigen::Vector3d(fit(s).transpose()); }, x.front(), x.back());
      if (degree == 1 || bends_gently(curve, samples)) break;
    }
  }

  SweepFit out;
  double cells = 0.0, covered = 0.0;
  for (const Sample& sample : samples) {
    cells += sample.num_cells;
    covered += sample.covered_cells;
  }
  out.union_fraction = covered > 0.0 ? cells / covered : 1.0;
  for (const Sample& sample : samples)
    out.sections.push_back({curve.project(sample.centroid).s, sample.centroid, sample.area, sample.major_axis,
                            std::sqrt(12.0 * sample.lambda_max), std::sqrt(12.0 * sample.lambda_min)});
  out.frame = SweepFrame(curve, first_normal(curve, e2, e3));
  out.largest_section_radius = largest_radius;
  return out;
}

}  // namespace myofem::cage
