// [joint]: the hinged body, kinematic or dynamic.

#include <gtest/gtest.h>

#include <cmath>

#include "scene/table_readers.hpp"
#include "table_fixture.hpp"

namespace {

using namespace myofem;
using namespace myofem::scene;
using namespace myofem::scene::testing;

const fem::Mesh mesh = two_bricks();
const Scene scene = scene_of(mesh);
const auto joint = [](TableReader& t) { return read_joint(t, scene); };
const std::string hinge = "hinge = [0.0, 0.0, -1.0]\naxis = [2.0, 0.0, 0.0]\ninsertion = [0.0, 0.5, -1.5]\nnset = \"ZMIN\"\n";

double radians(double degrees) { return degrees * M_PI / 180.0; }

TEST(ReadJoint, KinematicByDefault) {
  const JointSpec j = read_whole(hinge, "[joint]", joint);
  EXPECT_EQ(j.name, JointSpec{}.name);
  EXPECT_EQ(j.coupling, Coupling::kinematic);
  EXPECT_EQ(j.axis, Eigen::Vector3d::UnitX());  // made a unit vector
  EXPECT_EQ(j.nodes, *mesh.find_node_set("ZMIN"));
  EXPECT_EQ(j.min_angle, -M_PI);
  EXPECT_EQ(j.max_angle, M_PI);
  EXPECT_EQ(j.hand, j.insertion);  // the hand defaults to the insertion
  EXPECT_EQ(j.limit_stiffness, JointSpec{}.limit_stiffness);
}

TEST(ReadJoint, DynamicWithItsBody) {
  const JointSpec j = read_whole(hinge + R"(name = "forearm"
coupling = "dynamic"
rest_angle_deg = 5.0
initial_angle_deg = 10.0
limits_deg = [-20.0, 120.0]
mass = 100.0
hand = [0.0, 3.0, -1.0]
inertia = 500.0
hand_mass = 10.0
damping = 3.0
limit_stiffness = 1e9
tendon_rest_length = 0.7
tendon_max_force = 2e5
applied_force = [0.0, 0.0, 100.0]
)",
                                 "[joint]", joint);
  EXPECT_EQ(j.coupling, Coupling::dynamic);
  EXPECT_DOUBLE_EQ(j.rest_angle, radians(5.0));
  EXPECT_DOUBLE_EQ(j.initial_angle, radians(10.0));
  EXPECT_DOUBLE_EQ(j.min_angle, radians(-20.0));
  EXPECT_DOUBLE_EQ(j.max_angle, radians(120.0));
  EXPECT_DOUBLE_EQ(j.mass, 100.0);
  EXPECT_EQ(j.center_of_mass, 0.5 * (j.hinge + j.hand));  // default: mid hinge-hand
  EXPECT_DOUBLE_EQ(j.inertia, 500.0);
  EXPECT_DOUBLE_EQ(j.tendon_max_force, 2e5);
  EXPECT_EQ(j.applied_force, Eigen::Vector3d(0.0, 0.0, 100.0));
  // the tendons' force defaults to the muscle's F0
  const Scene with_f0 = scene_of(mesh, 3e5);
  const JointSpec with_muscle = read_whole(hinge + "coupling = \"dynamic\"\nmass = 1.0\nhand = [0.0, 3.0, -1.0]", "[joint]",
                                           [&](TableReader& t) { return read_joint(t, with_f0); });
  EXPECT_DOUBLE_EQ(with_muscle.tendon_max_force, 3e5);
}

TEST(ReadJoint, RefusesABodyThatCannotMove) {
  const auto fails = [](const std::string& text, int line, const std::string& words) {
    return fails_with(failure_of(text, "[joint]", joint), line, words);
  };
  EXPECT_TRUE(fails(hinge + "coupling = \"rigid\"", 5, "must be \"kinematic\" or \"dynamic\""));
  EXPECT_TRUE(fails(hinge + "coupling = \"dynamic\"\nhand = [0.0, 3.0, -1.0]", 1, "needs the body's mass > 0"));
  EXPECT_TRUE(fails(hinge + "coupling = \"dynamic\"\nmass = 1.0\ntendon_max_force = 1.0", 1, "needs the hand point"));
  EXPECT_TRUE(fails(hinge + "coupling = \"dynamic\"\nmass = 1.0\nhand = [0.0, 3.0, -1.0]", 1,
                    "tendon_max_force: missing: give tendon_max_force or a [muscle] max_isometric_force"));
  EXPECT_TRUE(fails(hinge + "limits_deg = [10.0, 5.0]", 5, "min < max"));
  EXPECT_TRUE(fails(hinge + "limits_deg = [0.0, 90.0]\ninitial_angle_deg = 100.0", 6, "must lie within limits_deg"));
  EXPECT_TRUE(fails("hinge = [0.0, 0.0, 0.0]\naxis = [1.0, 0.0, 0.0]\ninsertion = [3.0, 0.0, 0.0]\nnset = \"ZMIN\"", 3,
                    "insertion: must not lie on the hinge axis"));
  EXPECT_TRUE(fails(hinge + "name = \"\"", 5, "name: must not be empty"));
  EXPECT_TRUE(fails(hinge + "mass = -1.0", 5, "mass: must be >= 0"));
}

}  // namespace
