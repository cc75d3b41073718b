// The shipped arm (scenes/arm_flexion.toml): its three muscles' FEM meshes
// are cages made by `myofem cage` from their surfaces under assets/ as the
// scene loads ([muscles.mesh] generator = "cage"), and they start apart.
//  - Each muscle's mesh is its own cage (kept as arm_flexion.<muscle>.cage.inp),
//    its ORIGIN and INSERTION the cage's end faces as the cage defines them:
//    ORIGIN at the upper end (the shoulder), INSERTION at the elbow.
//  - At rest no muscle's boundary node or surface vertex is inside another
//    muscle's cage, nor within the contact margin of one: the clip does not
//    start with contact pushing the muscles apart (tools/make_arm_assets.py
//    leaves the room the cages need between the biceps and the brachialis).

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "model/model.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

const std::string arm_scene = std::string(MYOFEM_SOURCE_DIR) + "/scenes/arm_flexion.toml";

double mean_y(const fem::Mesh& mesh, const std::string& set) {
  const std::vector<int>& nodes = mesh.node_sets.at(set);
  double sum = 0.0;
  for (int n : nodes) sum += mesh.nodes(n, 1);
  return sum / static_cast<double>(nodes.size());
}

}  // namespace

TEST(ArmFlexion, EachMuscleIsTheCageOfItsSurfaceWithTheCagesEnds) {
  const scene::Scene scene = scene::load_scene(arm_scene);
  ASSERT_EQ(scene.muscles.size(), 3u);
  for (const scene::MuscleEntry& m : scene.muscles) {
    SCOPED_TRACE(m.name);
    EXPECT_EQ(std::filesystem::path(m.mesh.source_file).filename().string(), "arm_flexion." + m.name + ".cage.inp");
    ASSERT_TRUE(m.mesh.node_sets.count("ORIGIN"));
    ASSERT_TRUE(m.mesh.node_sets.count("INSERTION"));
    // one brick across: each end face's 8 nodes
    EXPECT_EQ(m.mesh.node_sets.at("ORIGIN").size(), 8u);
    EXPECT_EQ(m.mesh.node_sets.at("INSERTION").size(), 8u);
    // the muscles hang along y: the origin above, toward the shoulder, the insertion at the elbow
    EXPECT_GT(mean_y(m.mesh, "ORIGIN"), 15.0);
    EXPECT_LT(mean_y(m.mesh, "INSERTION"), 5.0);
    ASSERT_TRUE(m.fibers.has_value());
  }
}

TEST(ArmFlexion, TheMusclesStartApartByMoreThanTheContactMargin) {
  const scene::Scene scene = scene::load_scene(arm_scene);
  const model::Model model = model::build_model(scene, 0.0);
  ASSERT_TRUE(model.muscle_contact);
  const contact::MuscleContact& contact = *model.muscle_contact;
  // the surfaces ride on the cages and take part in the contact
  for (const contact::ContactBody& body : contact.bodies()) EXPECT_EQ(body.surfaces.size(), 1u) << body.name;
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(scene.mesh.nodes.data(), scene.mesh.num_dofs());
  EXPECT_EQ(contact.deepest_penetration(x), 0.0);
  const double closest = contact.closest_approach(x, 1.0);
  std::printf("closest approach at rest: %.4f cm (margin %.3f cm)\n", closest, contact.law().margin);
  EXPECT_GT(closest, contact.law().margin);
}
