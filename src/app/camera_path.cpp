#include "app/camera_path.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/errors.hpp"

namespace myofem::app {

namespace {

constexpr double pi = 3.14159265358979323846;

/// Cubic Hermite on [t0, t1] through p0, p1 with slopes m0, m1 (per unit time).
template <typename Value>
Value hermite(double t, double t0, double t1, const Value& p0, const Value& p1, const Value& m0, const Value& m1) {
  const double h = t1 - t0, s = (t - t0) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * h * m1;
}

}  // namespace

std::vector<Eigen::Vector3d> followed_centres(const std::vector<double>& times,
                                              const std::vector<Eigen::Vector3d>& centres, double tau) {
  std::vector<Eigen::Vector3d> followed(centres.size());
  for (std::size_t k = 0; k < centres.size(); ++k) {
    if (k == 0 || tau <= 0.0) {
      followed[k] = centres[k];
      continue;
    }
    const double blend = 1.0 - std::exp(-(times[k] - times[k - 1]) / tau);
    followed[k] = followed[k - 1] + blend * (centres[k] - followed[k - 1]);
  }
  return followed;
}

std::vector<Eigen::Vector3d> follow_offsets(const scene::Scene& scene, const std::vector<double>& times,
                                            const std::vector<Eigen::Vector3d>& centres) {
  if (!scene.camera.motion.follow || centres.empty()) return {};
  std::vector<Eigen::Vector3d> offsets = followed_centres(times, centres, scene.camera.motion.follow_time_constant);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& f : offsets) mean += f;
  mean /= static_cast<double>(offsets.size());
  for (Eigen::Vector3d& f : offsets) f -= mean;
  return offsets;
}

CameraPath::CameraPath(const scene::Scene& scene, const View& base, std::vector<Eigen::Vector3d> offsets)
    : m_base(base),
      m_offsets(std::move(offsets)),
      m_orbit(scene.camera.motion.orbit_deg_per_s * pi / 180.0),
      m_file(scene.file),
      m_camera_line(scene.camera.line) {
  for (const scene::CameraKey& key : scene.camera_keys)
    m_keys.push_back({key.time, key.eye.value_or(base.eye), key.target.value_or(base.target),
                      key.up ? Eigen::Vector3d(key.up->normalized()) : base.up, key.fov_deg.value_or(base.fov_deg),
                      key.line});
}

View CameraPath::from_keys(double time, int& line) const {
  View view = m_base;
  line = m_camera_line;
  if (m_keys.empty()) return view;
  // before the first key and after the last the camera holds still
  const auto after = std::upper_bound(m_keys.begin(), m_keys.end(), time,
                                      [](double t, const Key& key) { return t < key.time; });
  if (after == m_keys.begin() || after == m_keys.end()) {
    const Key& held = after == m_keys.begin() ? m_keys.front() : m_keys.back();
    view.eye = held.eye;
    view.target = held.target;
    view.up = held.up;
    view.fov_deg = held.fov_deg;
    line = held.line;
    return view;
  }
  const std::size_t i = static_cast<std::size_t>(after - m_keys.begin()) - 1;
  const Key& a = m_keys[i];
  const Key& b = m_keys[i + 1];
  line = b.line;
  // Catmull-Rom slopes on the keys' times; zero at the first and last key (the camera eases in and out)
  auto slope = [&](std::size_t k, auto field) {
    using Value = std::decay_t<decltype(field(m_keys[k]))>;
    if (k == 0 || k + 1 == m_keys.size()) return Value(field(m_keys[k]) * 0.0);
    return Value((field(m_keys[k + 1]) - field(m_keys[k - 1])) / (m_keys[k + 1].time - m_keys[k - 1].time));
  };
  auto interpolate = [&](auto field) {
    return hermite(time, a.time, b.time, field(a), field(b), slope(i, field), slope(i + 1, field));
  };
  view.eye = interpolate([](const Key& k) { return k.eye; });
  view.target = interpolate([](const Key& k) { return k.target; });
  const Eigen::Vector3d up = interpolate([](const Key& k) { return k.up; });
  view.up = up.norm() > 1e-9 ? Eigen::Vector3d(up.normalized()) : a.up;
  view.fov_deg = std::clamp(interpolate([](const Key& k) { return k.fov_deg; }), 1.0, 169.0);
  return view;
}

View CameraPath::at(long frame, double time) const {
  int line = 0;
  View view = from_keys(time, line);
  if (!m_offsets.empty()) {
    const Eigen::Vector3d& offset = m_offsets[static_cast<std::size_t>(std::clamp<long>(frame, 0, static_cast<long>(m_offsets.size()) - 1))];
    view.eye += offset;
    view.target += offset;
  }
  if (m_orbit != 0.0) view.eye = view.target + Eigen::AngleAxisd(m_orbit * time, m_base.up) * (view.eye - view.target);
  const Eigen::Vector3d look = view.target - view.eye;
  char when[48];
  std::snprintf(when, sizeof when, " at t = %.6g s", time);
  if (look.norm() < 1e-9) throw InputError(m_file, line, std::string("the camera's eye reaches its target") + when);
  if (view.up.cross(look).norm() < 1e-9 * look.norm())
    throw InputError(m_file, line, std::string("the camera looks along its up") + when);
  return view;
}

}  // namespace myofem::app
