// [material], and the tables of supports and loads.

#include <gtest/gtest.h>

#include "scene/table_readers.hpp"
#include "table_fixture.hpp"

namespace {

using namespace myofem;
using namespace myofem::scene;
using namespace myofem::scene::testing;

struct Material {
  MaterialModel model = MaterialModel::linear;
  fem::MaterialConstants constants{};
};
const auto material = [](TableReader& t) {
  Material m;
  read_material(t, m.model, m.constants);
  return m;
};
const std::string constants = "youngs_modulus = 1000.0\npoisson_ratio = 0.49\ndensity = 1.04\n";

TEST(ReadMaterial, ModelAndConstants) {
  const Material linear = read_whole(constants, "[material]", material);
  EXPECT_EQ(linear.model, MaterialModel::linear);  // the default
  EXPECT_DOUBLE_EQ(linear.constants.youngs_modulus, 1000.0);
  EXPECT_DOUBLE_EQ(linear.constants.poisson_ratio, 0.49);
  EXPECT_DOUBLE_EQ(linear.constants.density, 1.04);
  EXPECT_EQ(read_whole("model = \"corotational\"\n" + constants, "[material]", material).model,
            MaterialModel::corotational);
  EXPECT_EQ(read_whole("model = \"neo_hookean\"\n" + constants, "[material]", material).model,
            MaterialModel::neo_hookean);
}

TEST(ReadMaterial, RefusesUnknownModelsAndImpossibleConstants) {
  EXPECT_TRUE(fails_with(failure_of("model = \"rubber\"\n" + constants, "[material]", material), 1,
                         "unknown material model 'rubber' (known: linear, corotational, neo_hookean)"));
  EXPECT_TRUE(fails_with(failure_of("youngs_modulus = 1000.0\npoisson_ratio = 0.5\ndensity = 1.0", "[material]", material),
                         2, "poisson_ratio: must lie in (-1, 0.5)"));
  EXPECT_TRUE(fails_with(failure_of("youngs_modulus = -3.0\npoisson_ratio = 0.3\ndensity = 1.0", "[material]", material),
                         1, "youngs_modulus: must be > 0"));
  EXPECT_TRUE(fails_with(failure_of("youngs_modulus = 3.0\npoisson_ratio = 0.3", "[material]", material), 1,
                         "density: missing"));
}

TEST(ReadLoads, GravityFixedSetsNodalLoadsAndDamping) {
  const fem::Mesh mesh = two_bricks();
  const Scene scene = scene_of(mesh);
  EXPECT_EQ(read_whole("acceleration = [0.0, -980.0, 0.0]", "[gravity]", read_gravity), Eigen::Vector3d(0, -980, 0));
  const FixedSet fixed = read_whole("nset = \"ZMIN\"", "[[fixed]]", [&](TableReader& t) { return read_fixed(t, scene); });
  EXPECT_EQ(fixed.nset, "ZMIN");
  EXPECT_EQ(fixed.nodes, *mesh.find_node_set("ZMIN"));
  const NodalLoad load = read_whole("nset = \"ZMAX\"\nforce = [0.0, 0.0, -10.0]", "[[nodal_load]]",
                                    [&](TableReader& t) { return read_nodal_load(t, scene); });
  EXPECT_EQ(load.nodes, *mesh.find_node_set("ZMAX"));
  EXPECT_EQ(load.force, Eigen::Vector3d(0, 0, -10));
  const RayleighDamping none = read_whole("", "[damping]", read_damping);
  EXPECT_EQ(none.mass, RayleighDamping{}.mass);
  EXPECT_EQ(none.stiffness, RayleighDamping{}.stiffness);
  const RayleighDamping damping = read_whole("mass = 2.0\nstiffness = 3e-4", "[damping]", read_damping);
  EXPECT_DOUBLE_EQ(damping.mass, 2.0);
  EXPECT_DOUBLE_EQ(damping.stiffness, 3e-4);
  EXPECT_TRUE(fails_with(failure_of("mass = 1.0\nstiffness = -1e-3", "[damping]", read_damping), 2,
                         "[damping] stiffness: must be >= 0"));
  EXPECT_TRUE(fails_with(failure_of("acceleration = [0.0, -980.0]", "[gravity]", read_gravity), 1, "3 numbers"));
  EXPECT_TRUE(fails_with(failure_of("nset = \"ZMAX\"", "[[nodal_load]]", [&](TableReader& t) { return read_nodal_load(t, scene); }),
                         1, "force: missing"));
}

}  // namespace
