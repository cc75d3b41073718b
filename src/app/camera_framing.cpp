#include "app/camera_framing.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "util/errors.hpp"

namespace myofem::app {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double ground_gap_per_radius = 0.02;
constexpr int num_horizontal_candidates = 72;  // every 5 degrees, for a muscle along up
constexpr int num_orbit_samples = 24;          // angles a whole orbit is fitted at
constexpr double lit_weight = 0.15;            // of the lit side, against the share of the muscle seen

double radians(double degrees) { return degrees * pi / 180.0; }

Eigen::Vector3d box_centre(const embed::SurfaceVertices& points) {
  if (points.rows() == 0) return Eigen::Vector3d::Zero();
  return 0.5 * (points.colwise().minCoeff() + points.colwise().maxCoeff()).transpose();
}

/// The points' principal axis (unit; +z for fewer than two distinct points).
Eigen::Vector3d long_axis(const embed::SurfaceVertices& points) {
  if (points.rows() < 2) return Eigen::Vector3d::UnitZ();
  const Eigen::RowVector3d mean = points.colwise().mean();
  const Eigen::MatrixXd centred = points.rowwise() - mean;
  const Eigen::Matrix3d spread = centred.transpose() * centred;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(spread);
  if (!(eigen.eigenvalues()(2) > 1e-12 * (1.0 + spread.trace()))) return Eigen::Vector3d::UnitZ();
  return eigen.eigenvectors().col(2).normalized();
}

/// The support of the points along w, measured from `origin`.
double support(const embed::SurfaceVertices& points, const Eigen::Vector3d& origin, const Eigen::Vector3d& w) {
  double most = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < points.rows(); ++i) most = std::max(most, (points.row(i).transpose() - origin).dot(w));
  return most;
}

/// The rule that signs a direction when nothing else does: its first
/// clearly non-zero component positive.
bool is_canonical(const Eigen::Vector3d& w) {
  for (int d = 0; d < 3; ++d)
    if (std::abs(w(d)) > 1e-6) return w(d) > 0.0;
  return true;
}

/// The camera basis looking along -direction: right, true up, forward.
struct Basis {
  Eigen::Vector3d right, up, forward;
};
Basis basis(const Eigen::Vector3d& direction, const Eigen::Vector3d& up) {
  Basis b;
  b.forward = -direction.normalized();
  b.right = b.forward.cross(up).normalized();
  b.up = b.right.cross(b.forward);
  return b;
}

/// The share of the muscle's points that no prop hides, looking along
/// -direction (orthographic, on a coarse depth grid over the muscle).
class Visibility {
 public:
  Visibility(const embed::SurfaceVertices& muscle, const embed::SurfaceVertices& context,
             const embed::SurfaceTriangles& triangles, const Eigen::Vector3d& up)
      : m_context(context), m_triangles(triangles), m_up(up) {
    const Eigen::Index stride = std::max<Eigen::Index>(1, muscle.rows() / 800);
    for (Eigen::Index i = 0; i < muscle.rows(); i += stride) m_sample.push_back(muscle.row(i).transpose());
  }

  double operator()(const Eigen::Vector3d& direction) const {
    if (m_triangles.rows() == 0 || m_sample.empty()) return 1.0;
    constexpr int cells = 64;
    const Basis b = basis(direction, m_up);
    const Eigen::Vector3d toward = direction.normalized();
    Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), high = -low;
    for (const Eigen::Vector3d& p : m_sample) {
      const Eigen::Vector2d q(p.dot(b.right), p.dot(b.up));
      low = low.cwiseMin(q);
      high = high.cwiseMax(q);
    }
    const Eigen::Vector2d cell = ((high - low) / cells).cwiseMax(1e-9);
    std::vector<double> nearest(cells * cells, -std::numeric_limits<double>::infinity());
    // the props' depth toward the camera, the nearest in each cell whose centre they cover
    for (Eigen::Index t = 0; t < m_triangles.rows(); ++t) {
      Eigen::Vector3d corner[3];
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = m_context.row(m_triangles(t, k)).transpose();
        corner[k] = Eigen::Vector3d((p.dot(b.right) - low.x()) / cell.x(), (p.dot(b.up) - low.y()) / cell.y(), p.dot(toward));
      }
      const double x0 = std::min({corner[0].x(), corner[1].x(), corner[2].x()});
      const double x1 = std::max({corner[0].x(), corner[1].x(), corner[2].x()});
      const double y0 = std::min({corner[0].y(), corner[1].y(), corner[2].y()});
      const double y1 = std::max({corner[0].y(), corner[1].y(), corner[2].y()});
      if (x1 < 0.0 || y1 < 0.0 || x0 > cells || y0 > cells) continue;
      const double area = (corner[1].x() - corner[0].x()) * (corner[2].y() - corner[0].y()) -
                          (corner[2].x() - corner[0].x()) * (corner[1].y() - corner[0].y());
      if (std::abs(area) < 1e-12) continue;
      for (int j = std::max(0, static_cast<int>(std::ceil(y0 - 0.5))); j <= std::min(cells - 1, static_cast<int>(y1 - 0.5)); ++j)
        for (int i = std::max(0, static_cast<int>(std::ceil(x0 - 0.5))); i <= std::min(cells - 1, static_cast<int>(x1 - 0.5)); ++i) {
          const double x = i + 0.5, y = j + 0.5;
          const double w1 = ((x - corner[0].x()) * (corner[2].y() - corner[0].y()) - (corner[2].x() - corner[0].x()) * (y - corner[0].y())) / area;
          const double w2 = ((corner[1].x() - corner[0].x()) * (y - corner[0].y()) - (x - corner[0].x()) * (corner[1].y() - corner[0].y())) / area;
          if (w1 < 0.0 || w2 < 0.0 || w1 + w2 > 1.0) continue;
          const double depth = (1.0 - w1 - w2) * corner[0].z() + w1 * corner[1].z() + w2 * corner[2].z();
          double& cell_nearest = nearest[static_cast<std::size_t>(j * cells + i)];
          cell_nearest = std::max(cell_nearest, depth);
        }
    }
    long seen = 0;
    for (const Eigen::Vector3d& p : m_sample) {
      const int i = std::clamp(static_cast<int>((p.dot(b.right) - low.x()) / cell.x()), 0, cells - 1);
      const int j = std::clamp(static_cast<int>((p.dot(b.up) - low.y()) / cell.y()), 0, cells - 1);
      seen += nearest[static_cast<std::size_t>(j * cells + i)] <= p.dot(toward);
    }
    return static_cast<double>(seen) / static_cast<double>(m_sample.size());
  }

 private:
  const embed::SurfaceVertices& m_context;
  const embed::SurfaceTriangles& m_triangles;
  Eigen::Vector3d m_up;
  std::vector<Eigen::Vector3d> m_sample;
};

/// How well a camera on the side w (horizontal) shows the muscle: the share
/// of it the props leave visible from there (a little above), how far its
/// outline grows toward w over the clip (its bulge) per its size, and, to
/// settle near ties, whether it sees the side the key light falls on.
struct SideScore {
  const embed::SurfaceVertices& muscle;
  const embed::SurfaceVertices& rest;
  const Eigen::Vector3d rest_centre;
  const Visibility& visibility;
  const Eigen::Vector3d up;
  const double size;
  const Eigen::Vector3d toward_light;  // horizontal, unit (zero: no key light)
  double visible(const Eigen::Vector3d& w) const {
    const double elevation = radians(view_elevation_deg);
    return visibility(std::cos(elevation) * w + std::sin(elevation) * up);
  }
  double operator()(const Eigen::Vector3d& w) const {
    const double bulge = support(muscle, rest_centre, w) - support(rest, rest_centre, w);
    return visible(w) + bulge / size + lit_weight * std::max(0.0, w.dot(toward_light));
  }
};

/// Picks the better of two directions by `value`; a tie (within `tie`) goes to the canonical one.
template <typename Value>
Eigen::Vector3d better(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Value& value, double tie) {
  const double va = value(a), vb = value(b);
  if (std::abs(va - vb) <= tie) return is_canonical(a) ? a : b;
  return va > vb ? a : b;
}

/// The horizontal direction the camera looks from (unit, perpendicular to up).
Eigen::Vector3d viewing_side(const FramingGeometry& geometry, const embed::SurfaceVertices& muscle,
                             const embed::SurfaceVertices& rest, const Eigen::Vector3d& up) {
  const double size = std::max((rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm(), 1e-9);
  const Visibility visibility(rest, geometry.context, geometry.context_triangles, up);
  Eigen::Vector3d toward_light = -geometry.key_light;
  toward_light -= toward_light.dot(up) * up;
  toward_light = toward_light.norm() > 1e-6 ? Eigen::Vector3d(toward_light.normalized()) : Eigen::Vector3d::Zero();
  const SideScore score{muscle, rest, box_centre(rest), visibility, up, size, toward_light};
  const Eigen::Vector3d axis = long_axis(rest);
  const Eigen::Vector3d along = axis - axis.dot(up) * up;
  Eigen::Vector3d side;
  if (along.norm() > 0.45) {  // the axis is more than ~27 degrees off up: look at it from a side
    side = up.cross(along).normalized();
    side = better(side, -side, score, 1e-3);
  } else {  // a muscle along up: every horizontal direction is a side
    Eigen::Index least = 0;
    up.cwiseAbs().minCoeff(&least);
    const Eigen::Vector3d first = (Eigen::Vector3d::Unit(least) - up(least) * up).normalized();
    const Eigen::Vector3d second = up.cross(first);
    side = first;
    double best = score(first);
    for (int k = 1; k < num_horizontal_candidates; ++k) {
      const double angle = 2.0 * pi * k / num_horizontal_candidates;
      const Eigen::Vector3d w = std::cos(angle) * first + std::sin(angle) * second;
      const double s = score(w);
      if (s > best + 1e-3) {
        best = s;
        side = w;
      }
    }
  }
  // three-quarter: turned toward whichever side the props hide less from
  const Eigen::AngleAxisd turn(radians(view_three_quarter_deg), up);
  return better(turn * side, turn.inverse() * side, [&](const Eigen::Vector3d& w) { return score.visible(w); }, 0.02);
}

/// Eye and target as near as the points fit into the frustum's tangents
/// (kx, ky), the image centred on them (the target free in the image plane).
void fit_centred(const embed::SurfaceVertices& points, const Eigen::Vector3d& direction, const Eigen::Vector3d& up,
                 double kx, double ky, Eigen::Vector3d& eye, Eigen::Vector3d& target) {
  const Basis b = basis(direction, up);
  const Eigen::Vector3d centre = box_centre(points);
  const double inf = std::numeric_limits<double>::infinity();
  double ax = inf, bx = inf, ay = inf, by = inf;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d q = points.row(i).transpose() - centre;
    const double qr = q.dot(b.right), qu = q.dot(b.up), qf = q.dot(b.forward);
    ax = std::min(ax, qf - qr / kx);
    bx = std::min(bx, qf + qr / kx);
    ay = std::min(ay, qf - qu / ky);
    by = std::min(by, qf + qu / ky);
  }
  const double x = 0.5 * kx * (bx - ax), y = 0.5 * ky * (by - ay);
  const double e = std::min(0.5 * (ax + bx), 0.5 * (ay + by));  // the eye's depth along forward, from the centre
  target = centre + x * b.right + y * b.up;
  eye = target + e * b.forward;
}

/// The distance from `target` along `direction` at which the points fit.
double fit_distance(const embed::SurfaceVertices& points, const Eigen::Vector3d& target,
                    const Eigen::Vector3d& direction, const Eigen::Vector3d& up, double kx, double ky) {
  const Basis b = basis(direction, up);
  double distance = 0.0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d q = points.row(i).transpose() - target;
    const double needed = std::max(std::abs(q.dot(b.right)) / kx, std::abs(q.dot(b.up)) / ky) - q.dot(b.forward);
    distance = std::max(distance, needed);
  }
  return distance;
}

/// The least, over the clip's frames (points_per_frame consecutive rows
/// each), of the larger share of the frame's width or height the muscle spans.
double smallest_span(const embed::SurfaceVertices& points, Eigen::Index points_per_frame, const View& view,
                     double half_width, double half_height) {
  if (points_per_frame <= 0 || points.rows() % points_per_frame != 0) return 1.0;
  const Basis b = basis(view.eye - view.target, view.up);
  double smallest = 1.0;
  for (Eigen::Index first = 0; first < points.rows(); first += points_per_frame) {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (Eigen::Index i = first; i < first + points_per_frame; ++i) {
      const Eigen::Vector3d q = points.row(i).transpose() - view.eye;
      const double depth = std::max(q.dot(b.forward), 1e-12);
      const double x = q.dot(b.right) / depth / std::tan(half_width), y = q.dot(b.up) / depth / std::tan(half_height);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    smallest = std::min(smallest, 0.5 * std::max(x1 - x0, y1 - y0));
  }
  return std::max(smallest, 1e-6);
}

}  // namespace

Eigen::Vector3d view_up(const scene::Scene& scene) {
  if (scene.camera.up) return scene.camera.up->normalized();
  if (scene.gravity.norm() > 0.0) return -scene.gravity.normalized();
  return Eigen::Vector3d::UnitY();
}

View frame_view(const scene::Scene& scene, const FramingGeometry& geometry, double aspect) {
  const scene::CameraSpec& camera = scene.camera;
  View view;
  view.up = view_up(scene);
  view.fov_deg = camera.fov_deg;
  const embed::SurfaceVertices& rest = geometry.rest;
  const embed::SurfaceVertices& muscle = geometry.muscle.rows() > 0 ? geometry.muscle : rest;
  const embed::SurfaceVertices& muscle_rest = geometry.muscle_rest.rows() > 0 ? geometry.muscle_rest : muscle;
  const embed::SurfaceVertices& seen = geometry.muscle_followed.rows() > 0 ? geometry.muscle_followed : muscle;
  if (rest.rows() > 0) view.radius = std::max(0.5 * (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm(), 1e-3);
  view.radius = std::max(view.radius, 1e-3);

  const double half_height = 0.5 * radians(camera.fov_deg);
  const double half_width = std::atan(std::tan(half_height) * aspect);
  const bool orbit = camera.motion.orbit_deg_per_s != 0.0;
  if (muscle.rows() == 0) {
    view.target = camera.target.value_or(Eigen::Vector3d::Zero());
    view.eye = camera.eye.value_or(view.target + Eigen::Vector3d::UnitX());
  } else if (camera.eye) {
    view.eye = *camera.eye;
    view.target = camera.target.value_or(box_centre(seen));
  } else {
    const Eigen::Vector3d side = viewing_side(geometry, muscle, muscle_rest, view.up);
    const double elevation = radians(view_elevation_deg);
    const Eigen::Vector3d direction = std::cos(elevation) * side + std::sin(elevation) * view.up;
    auto fit = [&](double fill) {
      const double kx = fill * std::tan(half_width), ky = fill * std::tan(half_height);
      if (camera.target || orbit) {
        // centred on the target (an orbit turns about it): only the distance is free
        view.target = camera.target.value_or(box_centre(seen));
        double distance = fit_distance(seen, view.target, direction, view.up, kx, ky);
        if (orbit)
          for (int k = 1; k < num_orbit_samples; ++k) {
            const Eigen::AngleAxisd turn(2.0 * pi * k / num_orbit_samples, view.up);
            distance = std::max(distance, fit_distance(seen, view.target, turn * direction, view.up, kx, ky));
          }
        view.eye = view.target + std::max(distance, 1e-3 * view.radius) * direction;
      } else {
        fit_centred(seen, direction, view.up, kx, ky, view.eye, view.target);
      }
    };
    fit(view_fill);
    // a muscle that moves far for its size (a plucked string) shows small in
    // a frame that holds all its motion: the box may then fill more of it
    const double smallest = smallest_span(seen, geometry.points_per_frame, view, half_width, half_height);
    if (smallest < view_least_span && !orbit)
      fit(std::min(view_most_fill, view_fill * view_least_span / smallest));
  }
  const Eigen::Vector3d look = view.target - view.eye;
  if (look.norm() < 1e-9)
    throw InputError(scene.file, camera.line, "[camera] eye: must differ from target (" +
                                                  std::string(camera.target ? "given" : "the centre of the muscle") + ")");
  if (view.up.cross(look).norm() < 1e-9 * look.norm())
    throw InputError(scene.file, camera.line, "[camera] up: must not be parallel to the view direction");

  if (scene.render.ground_height) {
    view.ground_height = *scene.render.ground_height;
  } else {
    double lowest = muscle.rows() > 0 ? (muscle * view.up).minCoeff() : 0.0;
    if (geometry.context.rows() > 0) lowest = std::min(lowest, (geometry.context * view.up).minCoeff());
    view.ground_height = lowest - ground_gap_per_radius * view.radius;
  }
  return view;
}

View frame_view(const scene::Scene& scene, const embed::SurfaceVertices& points, double aspect) {
  FramingGeometry geometry;
  geometry.rest = points;
  geometry.muscle = points;
  geometry.muscle_rest = points;
  return frame_view(scene, geometry, aspect);
}

}  // namespace myofem::app
