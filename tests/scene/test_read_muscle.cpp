// [muscle], [[tendon]] and [quick_release].

#include <gtest/gtest.h>

#include <cmath>

#include "scene/table_readers.hpp"
#include "table_fixture.hpp"

namespace {

using namespace myofem;
using namespace myofem::scene;
using namespace myofem::scene::testing;

const fem::Mesh mesh = two_bricks();
const auto muscle = [](TableReader& t) { return read_muscle(t, mesh); };
const std::string f0 = "max_isometric_force = 2.77e5\n";

TEST(ReadMuscle, DefaultsAndEveryKey) {
  const MuscleSpec defaults = read_whole(f0, "[muscle]", muscle);
  EXPECT_EQ(defaults.fiber_direction, FiberDirection::zeta);
  EXPECT_FALSE(defaults.fiber_axis);
  EXPECT_EQ(defaults.fiber_force_split, FiberForceSplit::series);
  EXPECT_EQ(defaults.elements, (std::vector<int>{0, 1}));
  EXPECT_EQ(defaults.activation_values, MuscleSpec{}.activation_values);
  const MuscleSpec m = read_whole(f0 + R"(elements = "EALL"
fiber_direction = "eta"
fiber_length = 5.5
fiber_force_split = "cross_section"
max_shortening_velocity = 5.0
pennation_deg = 30.0
force_velocity = false
activation = [[0.0, 0.0], [0.5, 1.0]]
activation_dynamics = true
activation_time = 0.02
deactivation_time = 0.05
)",
                                  "[muscle]", muscle);
  EXPECT_DOUBLE_EQ(m.max_isometric_force, 2.77e5);
  EXPECT_EQ(m.fiber_direction, FiberDirection::eta);
  EXPECT_DOUBLE_EQ(m.fiber_length, 5.5);
  EXPECT_EQ(m.fiber_force_split, FiberForceSplit::cross_section);
  EXPECT_DOUBLE_EQ(m.max_shortening_velocity, 5.0);
  EXPECT_DOUBLE_EQ(m.pennation, M_PI / 6.0);
  EXPECT_FALSE(m.force_velocity);
  EXPECT_EQ(m.activation_times, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(m.activation_values, (std::vector<double>{0.0, 1.0}));
  EXPECT_TRUE(m.activation_dynamics);
  EXPECT_DOUBLE_EQ(m.activation_time, 0.02);
  EXPECT_DOUBLE_EQ(m.deactivation_time, 0.05);
  const MuscleSpec axis = read_whole(f0 + "fiber_direction = [1.0, 0.0, 0.1]\nfiber_force_split = \"paper\"", "[muscle]", muscle);
  ASSERT_TRUE(axis.fiber_axis);
  EXPECT_EQ(*axis.fiber_axis, Eigen::Vector3d(1.0, 0.0, 0.1));
  EXPECT_EQ(axis.fiber_force_split, FiberForceSplit::paper);
}

TEST(ReadMuscle, RefusesBadFibersAndSchedules) {
  const auto fails = [](const std::string& text, int line, const std::string& words) {
    return fails_with(failure_of(f0 + text, "[muscle]", muscle), line, words);
  };
  EXPECT_TRUE(fails("fiber_direction = \"z\"", 2, "must be \"xi\", \"eta\" or \"zeta\""));
  EXPECT_TRUE(fails("fiber_direction = [0.0, 0.0, 0.0]", 2, "fiber_direction: must not be zero"));
  EXPECT_TRUE(fails("fiber_force_split = \"local\"", 2, "\"series\", \"cross_section\" or \"paper\""));
  EXPECT_TRUE(fails("pennation_deg = 90.0", 2, "must lie in [0, 90)"));
  EXPECT_TRUE(fails("activation = [[0.0, 1.5]]", 2, "activation values must lie in [0, 1]"));
  EXPECT_TRUE(fails("activation = [[0.5, 1.0], [0.5, 0.0]]", 2, "knot times must increase"));
  EXPECT_TRUE(fails("activation = [[0.0, 1.0, 2.0]]", 2, "each knot must be [time_s, 1 value(s)]"));
  EXPECT_TRUE(fails("activation = []", 2, "must be an array of [time, ...] knots"));
  EXPECT_TRUE(fails_with(failure_of("fiber_length = 3.0", "[muscle]", muscle), 1, "max_isometric_force: missing"));
}

const Scene scene_with_f0 = scene_of(mesh, 1e5), scene_without = scene_of(mesh);
const auto tendon = [](TableReader& t) { return read_tendon(t, scene_with_f0); };

TEST(ReadTendon, AGroupFromANodeSetTowardItsAnchors) {
  const TendonSpec t = read_whole("nset = \"ZMAX\"\ndirection = [0.0, 0.0, 2.0]\nrest_length = 0.5", "[[tendon]]", tendon);
  EXPECT_EQ(t.name, "ZMAX");  // named after its set unless named
  EXPECT_EQ(t.nodes, *mesh.find_node_set("ZMAX"));
  EXPECT_EQ(t.direction, Eigen::Vector3d::UnitZ());  // made a unit vector
  EXPECT_DOUBLE_EQ(t.max_force, 1e5);                // the muscle's F0 by default
  EXPECT_EQ(t.slack, 0.0);
  EXPECT_FALSE(t.measure);
  const TendonSpec moved = read_whole(R"(name = "clamp"
nset = "ZMAX_CORNERS"
direction = [0.0, 0.0, 1.0]
rest_length = 0.5
slack = -0.1
max_force = 2e5
motion = [[0.0, 0.0, 0.0, 0.0], [1.0, 0.1, 0.0, 0.2]]
measure = true
)",
                                      "[[tendon]]", tendon);
  EXPECT_EQ(moved.name, "clamp");
  EXPECT_DOUBLE_EQ(moved.slack, -0.1);
  EXPECT_DOUBLE_EQ(moved.max_force, 2e5);
  EXPECT_EQ(moved.motion_times, (std::vector<double>{0.0, 1.0}));
  ASSERT_EQ(moved.motion_offsets.size(), 2u);
  EXPECT_EQ(moved.motion_offsets[1], Eigen::Vector3d(0.1, 0.0, 0.2));
  EXPECT_TRUE(moved.measure);
}

TEST(ReadTendon, RefusesWhatCannotPull) {
  const std::string base = "nset = \"ZMAX\"\ndirection = [0.0, 0.0, 1.0]\nrest_length = 0.5\n";
  EXPECT_TRUE(fails_with(failure_of(base + "slack = 0.5", "[[tendon]]", tendon), 4, "slack: must lie in (-rest_length, rest_length)"));
  EXPECT_TRUE(fails_with(failure_of("nset = \"ZMAX\"\ndirection = [0.0, 0.0, 0.0]\nrest_length = 0.5", "[[tendon]]", tendon),
                         2, "direction: must not be zero"));
  EXPECT_TRUE(fails_with(failure_of(base + "motion = [[0.0, 1.0]]", "[[tendon]]", tendon), 4, "each knot must be [time_s, 3 value(s)]"));
  EXPECT_TRUE(fails_with(failure_of(base, "[[tendon]]", [](TableReader& t) { return read_tendon(t, scene_without); }), 1,
                         "max_force: missing: give max_force or a [muscle] max_isometric_force"));
}

TEST(ReadQuickRelease, TheProtocolWithinTheSimulation) {
  const auto release = [](double duration) { return [duration](TableReader& t) { return read_quick_release(t, duration); }; };
  const QuickReleaseSpec defaults = read_whole("", "[quick_release]", release(1.0));
  EXPECT_EQ(defaults.release_time, QuickReleaseSpec{}.release_time);
  const QuickReleaseSpec q =
      read_whole("release_time = 0.2\nshortening = 1.0\nrelease_duration = 0.002", "[quick_release]", release(1.0));
  EXPECT_DOUBLE_EQ(q.release_time, 0.2);
  EXPECT_DOUBLE_EQ(q.shortening, 1.0);
  EXPECT_DOUBLE_EQ(q.release_duration, 0.002);
  EXPECT_TRUE(fails_with(failure_of("release_time = 0.9\nrelease_duration = 0.2", "[quick_release]", release(1.0)), 1,
                         "the release must end before [simulation] duration"));
}

}  // namespace
