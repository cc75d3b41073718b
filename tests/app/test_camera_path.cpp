// The camera over the clip (app/camera_path.hpp): through every key at its
// time, a smooth spline between (with eased ends: the midpoint of two keys
// is their mean), holding before the first and after the last key; a key's
// left-out fields are the default view's; follow lags the muscle's centre as
// a first-order filter; an orbit turns the eye about up through the target;
// an eye that reaches its target is an error at the key's line.

#include "app/camera_path.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "util/errors.hpp"

using namespace myofem;

namespace {

app::View base_view() {
  app::View view;
  view.eye = {10.0, 0.0, 0.0};
  view.target = Eigen::Vector3d::Zero();
  view.up = Eigen::Vector3d::UnitY();
  view.fov_deg = 35.0;
  return view;
}

scene::CameraKey key(double time, const Eigen::Vector3d& eye, double fov, int line) {
  scene::CameraKey k;
  k.time = time;
  k.eye = eye;
  k.fov_deg = fov;
  k.line = line;
  return k;
}

}  // namespace

TEST(CameraPath, ThroughEveryKeySmoothBetweenHoldingOutside) {
  scene::Scene scene;
  scene.file = "s.toml";
  scene.camera_keys = {key(1.0, {10.0, 0.0, 0.0}, 30.0, 3), key(2.0, {0.0, 0.0, 10.0}, 50.0, 8),
                       key(4.0, {-10.0, 5.0, 0.0}, 40.0, 12)};
  const app::CameraPath path(scene, base_view(), {});
  for (const auto& k : scene.camera_keys) {
    const app::View v = path.at(0, k.time);
    EXPECT_TRUE(v.eye.isApprox(*k.eye)) << k.time;
    EXPECT_DOUBLE_EQ(v.fov_deg, *k.fov_deg);
    EXPECT_TRUE(v.target.isApprox(Eigen::Vector3d::Zero())) << "left out: the default view's";
  }
  EXPECT_TRUE(path.at(0, 0.0).eye.isApprox(Eigen::Vector3d(10.0, 0.0, 0.0))) << "holds before the first key";
  EXPECT_TRUE(path.at(0, 9.0).eye.isApprox(Eigen::Vector3d(-10.0, 5.0, 0.0))) << "holds after the last";
  // no jump anywhere on the path, sampled finely
  Eigen::Vector3d previous = path.at(0, 1.0).eye;
  for (double t = 1.01; t <= 4.0; t += 0.01) {
    const Eigen::Vector3d eye = path.at(0, t).eye;
    EXPECT_LT((eye - previous).norm(), 0.5) << "a jump at t = " << t;
    previous = eye;
  }
  // two keys alone: eased at both ends, the midpoint is the mean
  scene.camera_keys = {key(0.0, {10.0, 0.0, 0.0}, 30.0, 3), key(2.0, {0.0, 4.0, 10.0}, 50.0, 8)};
  const app::CameraPath two(scene, base_view(), {});
  EXPECT_TRUE(two.at(0, 1.0).eye.isApprox(Eigen::Vector3d(5.0, 2.0, 5.0)));
  EXPECT_DOUBLE_EQ(two.at(0, 1.0).fov_deg, 40.0);
}

TEST(CameraPath, FollowLagsTheCentreAndOrbitTurnsTheEye) {
  const std::vector<double> times{0.0, 0.1, 0.2, 0.3};
  const std::vector<Eigen::Vector3d> centres(4, Eigen::Vector3d(0.0, -1.0, 0.0));
  std::vector<Eigen::Vector3d> step = centres;
  step[0] = Eigen::Vector3d::Zero();  // the centre drops by 1 at the first step and stays
  const auto rigid = app::followed_centres(times, step, 0.0);
  EXPECT_TRUE(rigid[2].isApprox(step[2]));
  const auto lagged = app::followed_centres(times, step, 0.1);
  EXPECT_NEAR(lagged[1].y(), -(1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(lagged[3].y(), -(1.0 - std::exp(-3.0)), 1e-12);

  scene::Scene scene;
  scene.camera.motion.orbit_deg_per_s = 90.0;
  const app::CameraPath orbit(scene, base_view(), {});
  const app::View quarter = orbit.at(0, 1.0);
  EXPECT_TRUE(quarter.eye.isApprox(Eigen::Vector3d(0.0, 0.0, -10.0), 1e-9)) << quarter.eye.transpose();
  EXPECT_TRUE(quarter.target.isApprox(Eigen::Vector3d::Zero()));
}

TEST(CameraPath, AnEyeOnItsTargetIsAnErrorAtTheKeysLine) {
  scene::Scene scene;
  scene.file = "s.toml";
  scene.camera_keys = {key(0.0, {1.0, 0.0, 0.0}, 30.0, 3), key(1.0, {-1.0, 0.0, 0.0}, 30.0, 8)};
  const app::CameraPath path(scene, base_view(), {});
  try {
    path.at(0, 0.5);  // the eye passes through the target, the origin
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 8);
    EXPECT_NE(std::string(e.what()).find("reaches its target at t = 0.5 s"), std::string::npos) << e.what();
  }
}
