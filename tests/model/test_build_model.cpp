// The model a scene builds: what its tables become in the muscle's equations.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "model/model.hpp"
#include "scene/scene.hpp"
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

/// Loads `text` expecting an InputError; returns its line.
int error_line(const std::string& text, const std::string& expected_words) {
  try {
    scene::load_scene(write_scene("bad.toml", text));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected_words), std::string::npos) << e.what();
    return e.where().line;
  }
  ADD_FAILURE() << "no error for scene containing: " << expected_words;
  return -1;
}

const char* box_scene = R"([mesh]
generator = "box"
size = [1.0, 2.0, 6.0]
divisions = [1, 2, 4]
[material]
model = "linear"
youngs_modulus = 1000.0
poisson_ratio = 0.49
density = 1.04
[gravity]
acceleration = [0.0, 0.0, -980.0]
[[fixed]]
nset = "zmin"
[[nodal_load]]
nset = "ZMAX"
force = [0.0, 0.0, -10]
[damping]
mass = 0.5
stiffness = 0.01
[simulation]
duration = 2.0
output_interval = 0.01
rtol = 1e-6
atol = 1e-8
)";

}  // namespace

TEST(BuildModel, TendonSlackMovesTheAnchorCloser) {
  const std::string tendon = "[[tendon]]\nnset = \"ZMAX\"\ndirection = [0.0, 0.0, 2.0]\nrest_length = 2.0\nmax_force = 100.0\n";
  auto tension_after = [&](const std::string& slack, double dz) {
    const scene::Scene s = scene::load_scene(write_scene("slack.toml", std::string(box_scene) + tendon + slack));
    const model::Model model = model::build_model(s, 0.0);
    const auto& group = model.tendons.groups().at(0);
    const int node = group.nodes.at(0);
    Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(s.mesh.nodes.transpose().eval().data(), s.mesh.num_dofs());
    const double distance = (group.anchor(0, 0.0) - x.segment<3>(3 * node)).norm();
    // away from the anchor (it lies along +z) by dz
    for (int n : group.nodes) x[3 * n + 2] -= dz;
    return std::pair{distance, model.tendons.tension(0, 0, x, 0.0)};
  };
  EXPECT_DOUBLE_EQ(tension_after("", 0.0).first, 2.0);  // no slack: taut at rest
  EXPECT_GT(tension_after("", 0.01).second, 0.0);
  EXPECT_DOUBLE_EQ(tension_after("slack = 0.5\n", 0.0).first, 1.5);
  EXPECT_EQ(tension_after("slack = 0.5\n", 0.49).second, 0.0);  // slack until the node has moved 0.5 cm
  EXPECT_GT(tension_after("slack = 0.5\n", 0.51).second, 0.0);
  EXPECT_GT(tension_after("slack = -0.1\n", 0.0).second, 0.0);  // pre-stretched: pulls at rest
  const std::string base = std::string(box_scene) + tendon;
  EXPECT_EQ(error_line(base + "slack = 2.0\n", "slack"), 30);
  EXPECT_EQ(error_line(base + "slack = -2.5\n", "slack"), 30);
}
