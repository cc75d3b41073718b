// What src/model hands the commands, each alone: the experiments' set-up
// (the paper's series of lengths, the quick-release protocol from the
// scene), the one jointed-or-not equilibrium choice, and `info`'s summary
// of a box against the counts and mass a C3D20 box has by construction.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "model/model.hpp"
#include "model/model_summary.hpp"
#include "model/quick_release.hpp"
#include "model/static_equilibrium.hpp"
#include "model/static_solution.hpp"
#include "model/tension_length.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

std::string write_scene(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           std::to_string(::getpid()) + ".toml";
  std::ofstream(path) << text;
  return path;
}

// 1 x 2 x 4 bricks over 1 x 2 x 6 cm, held at z = 0, loaded at the top
const char* box_scene = R"([mesh]
generator = "box"
size = [1.0, 2.0, 6.0]
divisions = [1, 2, 4]
[material]
model = "linear"
youngs_modulus = 1000.0
poisson_ratio = 0.3
density = 1.04
[[fixed]]
nset = "zmin"
[[nodal_load]]
nset = "ZMAX"
force = [0.0, 0.0, -10]
[simulation]
duration = 0.7
output_interval = 0.02
)";

}  // namespace

TEST(ModelResults, TensionLengthSeriesIsEvenFromHalfToOnePointSixThenTheRestLength) {
  for (int n : {2, 5, 23}) {
    const std::vector<double> lengths = model::tension_length_series(n);
    ASSERT_EQ(lengths.size(), static_cast<std::size_t>(n) + 1);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(lengths[i], 0.5 + 1.1 * i / (n - 1), 1e-15) << i;
    EXPECT_DOUBLE_EQ(lengths.front(), 0.5);
    EXPECT_DOUBLE_EQ(lengths[n - 1], 1.6);
    EXPECT_EQ(lengths.back(), 1.0);
  }
}

TEST(ModelResults, QuickReleaseProtocolIsTheScenesWithTheSpecsDefaults) {
  const scene::Scene bare = scene::load_scene(write_scene(box_scene));
  const model::QuickReleaseProtocol defaults = model::quick_release_protocol(bare);
  const scene::QuickReleaseSpec spec;
  EXPECT_EQ(defaults.release_time, spec.release_time);
  EXPECT_EQ(defaults.shortening, spec.shortening);
  EXPECT_EQ(defaults.release_duration, spec.release_duration);
  EXPECT_EQ(defaults.duration, 0.7);
  EXPECT_EQ(defaults.output_interval, 0.02);

  const scene::Scene given = scene::load_scene(write_scene(
      std::string(box_scene) + "[quick_release]\nrelease_time = 0.2\nshortening = 0.4\nrelease_duration = 0.002\n"));
  const model::QuickReleaseProtocol protocol = model::quick_release_protocol(given);
  EXPECT_EQ(protocol.release_time, 0.2);
  EXPECT_EQ(protocol.shortening, 0.4);
  EXPECT_EQ(protocol.release_duration, 0.002);
}

TEST(ModelResults, WithoutAJointTheEquilibriumIsTheMusclesAlone) {
  const scene::Scene scene = scene::load_scene(write_scene(box_scene));
  const model::Model model = model::build_model(scene, 0.0);
  const model::Equilibrium equilibrium = model::model_equilibrium(model, 0.0);
  EXPECT_FALSE(equilibrium.joint_angle);
  const Eigen::VectorXd alone = model::static_equilibrium(model, 0.0);
  ASSERT_EQ(equilibrium.displacement.size(), alone.size());
  EXPECT_EQ(equilibrium.displacement, alone);  // the same solve, bit for bit

  // static's full displacement: zero on the held face, the loaded top pushed down
  const model::StaticSolution solution = model::solve_static(model);
  ASSERT_EQ(solution.displacement.size(), scene.mesh.num_dofs());
  for (int node : *scene.mesh.find_node_set("zmin"))
    EXPECT_EQ(solution.displacement.segment<3>(3 * node).norm(), 0.0) << node;
  for (int node : *scene.mesh.find_node_set("zmax")) EXPECT_LT(solution.displacement[3 * node + 2], 0.0) << node;
  EXPECT_FALSE(solution.joint_angle);
  EXPECT_TRUE(solution.penetrations.empty());
}

TEST(ModelResults, SummaryOfABoxHasItsNodesElementsFreeDofsAndMass) {
  const scene::Scene scene = scene::load_scene(write_scene(box_scene));
  const model::Model model = model::build_model(scene, 0.0, model::ModelParts::summary);
  const model::ModelSummary s = model::summarise(scene, model);
  // a C3D20 box of nx x ny x nz bricks: the corner grid and one mid-edge node per brick edge
  const int nx = 1, ny = 2, nz = 4;
  const int corners = (nx + 1) * (ny + 1) * (nz + 1);
  const int edges = nx * (ny + 1) * (nz + 1) + ny * (nx + 1) * (nz + 1) + nz * (nx + 1) * (ny + 1);
  EXPECT_EQ(s.num_nodes, corners + edges);
  EXPECT_EQ(s.num_elements, nx * ny * nz);
  EXPECT_EQ(s.num_dofs, 3 * (corners + edges));
  // the held face z = 0: its corner grid and its mid-edge nodes
  const int held = (nx + 1) * (ny + 1) + nx * (ny + 1) + ny * (nx + 1);
  EXPECT_EQ(s.num_free_dofs, 3 * (corners + edges - held));
  EXPECT_NEAR(s.mass, 1.04 * 1.0 * 2.0 * 6.0, 1e-12);
  EXPECT_EQ(s.num_fibers, 0);
  EXPECT_EQ(s.num_tendons, 0);
  EXPECT_EQ(s.material, "linear");
  EXPECT_FALSE(s.joint);
}
