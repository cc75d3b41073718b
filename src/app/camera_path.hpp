#pragma once
/// @file camera_path.hpp
/// The camera over the clip: the [[camera_key]]s interpolated in time (a
/// Catmull-Rom spline through the keys' eyes, targets, ups and fields of
/// view, at their times: the view passes through every key exactly, and
/// neither its position nor its direction jumps), then, from [camera],
/// following the muscle's centre through a first-order lag, then an orbit
/// about the up axis through the target. What a key leaves out is the
/// default view's (the framing's); without keys the camera is that view.

#include <Eigen/Core>

#include <vector>

#include "app/camera_framing.hpp"
#include "scene/scene.hpp"

namespace myofem::app {

/// A first-order lag of the centres (time constant tau, s; 0: the centres
/// themselves), exact for centres linear between the samples: f_0 = c_0,
/// f_k = f_{k-1} + (1 - exp(-(t_k - t_{k-1}) / tau)) (c_k - f_{k-1}).
std::vector<Eigen::Vector3d> followed_centres(const std::vector<double>& times,
                                              const std::vector<Eigen::Vector3d>& centres, double tau);

/// How far a following camera has moved at each frame: its followed centre
/// less their mean over the clip (zero without follow).
std::vector<Eigen::Vector3d> follow_offsets(const scene::Scene& scene, const std::vector<double>& times,
                                            const std::vector<Eigen::Vector3d>& centres);

class CameraPath {
 public:
  /// Keeps what it needs (copies).
  /// @param[in] base the default view (ground and radius are passed through)
  /// @param[in] offsets follow_offsets for each frame of the clip (empty: no follow)
  CameraPath(const scene::Scene& scene, const View& base, std::vector<Eigen::Vector3d> offsets);

  /// The view at clip frame `frame`, time `time` (s). Throws InputError
  /// (at the [[camera_key]] or [camera] line) when the eye reaches the target
  /// or looks along up there.
  View at(long frame, double time) const;

  /// Whether the camera changes over the clip.
  bool moves() const { return m_keys.size() > 1 || !m_offsets.empty() || m_orbit != 0.0; }

 private:
  struct Key {
    double time;
    Eigen::Vector3d eye, target, up;
    double fov_deg;
    int line;
  };
  View from_keys(double time, int& line) const;

  View m_base;
  std::vector<Key> m_keys;
  std::vector<Eigen::Vector3d> m_offsets;
  double m_orbit = 0.0;  ///< rad/s
  std::string m_file;
  int m_camera_line = 0;
};

}  // namespace myofem::app
