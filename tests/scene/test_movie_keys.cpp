// The movie's scene keys (scene/movie_keys.hpp): [camera] orbit and follow,
// [[camera_key]], and the [render] keys of the field, the overlay and the
// shading are read with their defaults and checked, errors naming the file
// and line; none of them enters the trajectory cache's fingerprint (a cached
// clip can be re-rendered with other settings).

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "scene/scene.hpp"
#include "scene/scene_fingerprint.hpp"
#include "util/errors.hpp"

using namespace myofem;

namespace {

std::string write_scene(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

const std::string box = R"([mesh]
generator = "box"
size = [1.0, 1.0, 6.0]
divisions = [1, 1, 2]
[material]
youngs_modulus = 1000.0
poisson_ratio = 0.3
density = 1.0
[[fixed]]
nset = "ZMIN"
)";

/// The InputError's line and message for `extra` appended to the box.
std::pair<int, std::string> error_of(const std::string& extra) {
  const std::string path = write_scene("bad.toml", box + extra);
  try {
    scene::load_scene(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    return {e.where().line, e.what()};
  }
  ADD_FAILURE() << "no error for:\n" << extra;
  return {0, ""};
}

}  // namespace

TEST(MovieKeys, DefaultsWhenLeftOut) {
  const scene::Scene s = scene::load_scene(write_scene("plain.toml", box));
  EXPECT_EQ(s.camera.motion.orbit_deg_per_s, 0.0);
  EXPECT_FALSE(s.camera.motion.follow);
  EXPECT_TRUE(s.camera_keys.empty());
  EXPECT_EQ(s.render.field.field, scene::ColorBy::none);
  EXPECT_FALSE(s.render.field.range);
  EXPECT_FALSE(s.render.overlay.enabled);
  EXPECT_GT(s.render.shading.fiber_highlight, 0.0);
  EXPECT_TRUE(s.render.shading.contact_shadow);
}

TEST(MovieKeys, ReadsEveryKey) {
  const scene::Scene s = scene::load_scene(write_scene("all.toml", box + R"(
[camera]
orbit_deg_per_s = 12.5
follow = true
follow_time_constant = 0.25
[[camera_key]]
time = 0.0
eye = [10.0, 0.0, 3.0]
[[camera_key]]
time = 1.5
target = [0.0, 0.0, 2.0]
up = [0.0, 1.0, 0.0]
fov_deg = 30.0
[render]
color_by = "fiber_stretch"
color_map = "magma"
color_range = [0.8, 1.2]
color_bar = false
overlay = true
overlay_plot = "uy"
overlay_nset = "ZMAX"
fiber_highlight = 0.0
contact_shadow = false
)"));
  EXPECT_EQ(s.camera.motion.orbit_deg_per_s, 12.5);
  EXPECT_TRUE(s.camera.motion.follow);
  EXPECT_EQ(s.camera.motion.follow_time_constant, 0.25);
  ASSERT_EQ(s.camera_keys.size(), 2u);
  EXPECT_EQ(*s.camera_keys[0].eye, Eigen::Vector3d(10.0, 0.0, 3.0));
  EXPECT_FALSE(s.camera_keys[0].target);
  EXPECT_EQ(s.camera_keys[1].time, 1.5);
  EXPECT_EQ(*s.camera_keys[1].fov_deg, 30.0);
  EXPECT_EQ(s.render.field.field, scene::ColorBy::fiber_stretch);
  EXPECT_EQ(*s.render.field.map, scene::ColorMap::magma);
  EXPECT_EQ((*s.render.field.range)[1], 1.2);
  EXPECT_FALSE(s.render.field.color_bar);
  EXPECT_TRUE(s.render.overlay.enabled);
  EXPECT_EQ(s.render.overlay.plot, scene::OverlayPlot::uy);
  EXPECT_EQ(s.render.overlay.nset, "ZMAX");
  EXPECT_EQ(s.render.shading.fiber_highlight, 0.0);
  EXPECT_FALSE(s.render.shading.contact_shadow);
}

TEST(MovieKeys, BadValuesNameTheirLine) {
  struct Case {
    std::string text, words;
    int line;  // in the appended text, counting from the box's end
  };
  const int base = 10;  // the box's lines
  for (const Case& c : {Case{"[render]\ncolor_by = \"strain\"\n", "unknown field 'strain'", 2},
                        Case{"[render]\ncolor_map = \"jet\"\n", "unknown map 'jet'", 2},
                        Case{"[render]\ncolor_range = [1.0, 0.5]\n", "low < high", 2},
                        Case{"[render]\noverlay_plot = \"speed\"\n", "unknown column 'speed'", 2},
                        Case{"[render]\noverlay_plot = \"ux\"\n", "give overlay_nset", 2},
                        Case{"[render]\noverlay_plot = \"ux\"\noverlay_nset = \"NOPE\"\n", "unknown node set 'NOPE'", 3},
                        Case{"[render]\nfiber_highlight = 2.0\n", "[0, 1]", 2},
                        Case{"[render]\ncolour_by = \"activation\"\n", "colour_by", 2},
                        Case{"[camera]\nfollow_time_constant = -1.0\n", "must be >= 0", 2},
                        Case{"[[camera_key]]\ntime = 1.0\n[[camera_key]]\ntime = 0.5\n", "later than the key before", 4},
                        Case{"[[camera_key]]\neye = [1.0, 0.0, 0.0]\n", "time: missing", 1},
                        Case{"[[camera_key]]\ntime = 0.0\neye = [1.0, 0.0, 0.0]\ntarget = [1.0, 0.0, 0.0]\n",
                             "must differ from target", 3},
                        Case{"[[camera_key]]\ntime = 0.0\nfov_deg = 175.0\n", "below 170", 3}}) {
    const auto [line, what] = error_of(c.text);
    EXPECT_NE(what.find(c.words), std::string::npos) << what;
    EXPECT_EQ(line, base + c.line) << what;
  }
}

TEST(MovieKeys, StayOutOfTheTrajectoryFingerprint) {
  const scene::Scene plain = scene::load_scene(write_scene("plain.toml", box));
  const scene::Scene styled = scene::load_scene(write_scene("styled.toml", box + R"(
[camera]
orbit_deg_per_s = 10.0
follow = true
[[camera_key]]
time = 0.5
eye = [5.0, 5.0, 5.0]
[render]
color_by = "von_mises"
overlay = true
contact_shadow = false
)"));
  EXPECT_EQ(scene::trajectory_fingerprint(plain), scene::trajectory_fingerprint(styled));
}
