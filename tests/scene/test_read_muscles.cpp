// Scenes of several muscles: [[muscles]] entries, their union as the scene's
// mesh, `muscle = NAME` on the per-muscle entries, [muscle_contact], and one
// muscle split off as a scene of its own (scene::muscle_scene).

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "scene/muscle_scene.hpp"
#include "scene/scene.hpp"
#include "scene/scene_fingerprint.hpp"
#include "util/errors.hpp"

using namespace myofem;

namespace {

std::string write_scene(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           std::to_string(::getpid()) + ".toml";
  std::ofstream(path) << text;
  return path;
}

std::string muscle_entry(const std::string& name, double y) {
  return "[[muscles]]\nname = \"" + name + "\"\n[muscles.mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 4.0]\n"
         "divisions = [1, 1, 2]\norigin = [0.0, " + std::to_string(y) + ", 0.0]\n[muscles.material]\nmodel = \"linear\"\n"
         "youngs_modulus = 1000.0\npoisson_ratio = 0.4\ndensity = 1.04\n";
}

const std::string two = muscle_entry("upper", 3.0) + "[muscles.fibers]\nmax_isometric_force = 2e5\n" + muscle_entry("lower", 0.0) +
                        "[[fixed]]\nmuscle = \"lower\"\nnset = \"ZMIN\"\n[[fixed]]\nmuscle = \"upper\"\nnset = \"ZMIN\"\n"
                        "[[tendon]]\nmuscle = \"upper\"\nnset = \"ZMAX\"\ndirection = [0.0, 0.0, 1.0]\nrest_length = 1.0\n"
                        "[muscle_contact]\nstiffness = 1e6\nmargin = 0.02\n";

/// The message of the InputError loading `text` throws (empty when none).
std::string error_of(const std::string& text) {
  try {
    scene::load_scene(write_scene(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ReadMuscles, TheSceneMeshIsTheUnionInOrderAndSetsAreEachMuscles) {
  const scene::Scene s = scene::load_scene(write_scene(two));
  ASSERT_EQ(s.muscles.size(), 2u);
  const int per = s.muscles[0].mesh.num_nodes();
  EXPECT_EQ(s.mesh.num_nodes(), 2 * per);
  EXPECT_EQ(s.mesh.num_elements(), s.muscles[0].mesh.num_elements() + s.muscles[1].mesh.num_elements());
  EXPECT_EQ(s.muscles[1].first_node, per);
  // the second muscle's nodes follow the first's, where its own mesh has them
  EXPECT_TRUE(s.mesh.nodes.bottomRows(per).isApprox(s.muscles[1].mesh.nodes));
  EXPECT_DOUBLE_EQ(s.mesh.nodes(0, 1), 3.0);
  // [[fixed]] of "lower" names its own ZMIN, offset into the union
  ASSERT_EQ(s.fixed.size(), 2u);
  EXPECT_EQ(s.fixed[0].muscle, 1);
  for (int node : s.fixed[0].nodes) EXPECT_GE(node, per);
  for (int node : s.fixed[1].nodes) EXPECT_LT(node, per);
  EXPECT_EQ(s.fixed[0].nodes.size(), s.muscles[1].mesh.find_node_set("ZMIN")->size());
  // the tendon's force defaults to its own muscle's F0
  ASSERT_EQ(s.tendons.size(), 1u);
  EXPECT_DOUBLE_EQ(s.tendons[0].max_force, 2e5);
  EXPECT_EQ(s.tendons[0].muscle, 0);
  ASSERT_TRUE(s.muscle_contact);
  EXPECT_DOUBLE_EQ(s.muscle_contact->law.stiffness, 1e6);
  EXPECT_DOUBLE_EQ(s.muscle_contact->law.margin, 0.02);
  // qualified node sets in the union
  ASSERT_NE(s.mesh.find_node_set("LOWER.ZMIN"), nullptr);
  EXPECT_EQ(s.mesh.find_node_set("LOWER.ZMIN")->size(), s.fixed[0].nodes.size());
}

TEST(ReadMuscles, OneMuscleAsASceneOfItsOwn) {
  const scene::Scene s = scene::load_scene(write_scene(two));
  const scene::Scene lower = scene::muscle_scene(s, 1);
  EXPECT_EQ(lower.mesh.num_nodes(), s.muscles[1].mesh.num_nodes());
  ASSERT_EQ(lower.fixed.size(), 1u);
  EXPECT_EQ(lower.fixed[0].nodes, *s.muscles[1].mesh.find_node_set("ZMIN"));
  EXPECT_TRUE(lower.tendons.empty());
  EXPECT_FALSE(lower.muscle);
  const scene::Scene upper = scene::muscle_scene(s, 0);
  ASSERT_EQ(upper.tendons.size(), 1u);
  EXPECT_EQ(upper.tendons[0].nodes, *s.muscles[0].mesh.find_node_set("ZMAX"));
  EXPECT_EQ(upper.measured_tendon, 0);
  ASSERT_TRUE(upper.muscle);
  EXPECT_DOUBLE_EQ(upper.muscle->max_isometric_force, 2e5);
}

TEST(ReadMuscles, RefusesEntriesThatDoNotSayTheirMuscle) {
  EXPECT_NE(error_of(two + "[[nodal_load]]\nnset = \"ZMAX\"\nforce = [0.0, 0.0, 1.0]\n").find("muscle: missing"),
            std::string::npos);
  EXPECT_NE(error_of(two + "[[nodal_load]]\nmuscle = \"middle\"\nnset = \"ZMAX\"\nforce = [0.0, 0.0, 1.0]\n")
                .find("no muscle named 'middle'"),
            std::string::npos);
  EXPECT_NE(error_of(muscle_entry("a", 0.0) + muscle_entry("A", 3.0)).find("already named"), std::string::npos);
  EXPECT_NE(error_of(two + "[mesh]\ngenerator = \"box\"\n").find("its own [muscles.mesh]"), std::string::npos);
  EXPECT_NE(error_of("[[muscles]]\nname = \"x\"\n").find("[muscles.mesh]"), std::string::npos);
  // a single-muscle scene refuses the key, and [muscle_contact]
  const std::string single =
      "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 1.0]\ndivisions = [1, 1, 1]\n[material]\nmodel = \"linear\"\n"
      "youngs_modulus = 1000.0\npoisson_ratio = 0.4\ndensity = 1.0\n";
  EXPECT_NE(error_of(single + "[[fixed]]\nmuscle = \"x\"\nnset = \"ZMIN\"\n").find("the scene has one muscle"),
            std::string::npos);
  EXPECT_NE(error_of(single + "[muscle_contact]\nstiffness = 1e6\n").find("needs several"), std::string::npos);
  EXPECT_NE(error_of(two + "[muscle_contact]\n").find("muscle_contact"), std::string::npos);
  // [reduction] is read in a scene of several muscles; its cubature is refused there, at its key's line
  const std::string cubature = error_of(two + "[reduction]\nmodes = 10\ncubature_tolerance = 0.01\n");
  EXPECT_NE(cubature.find("cubature_tolerance: is not supported in a scene of several muscles"), std::string::npos)
      << cubature;
  EXPECT_NE(cubature.find(".toml:" + std::to_string(std::count(two.begin(), two.end(), '\n') + 3) + ":"),
            std::string::npos)
      << cubature;
}

TEST(ReadMuscles, ReadsReductionInASceneOfSeveralMuscles) {
  const scene::Scene s = scene::load_scene(write_scene(two + "[reduction]\nmodes = 10\nmodal_derivatives = 2\n"));
  ASSERT_TRUE(s.reduction.has_value());
  EXPECT_EQ(s.reduction->modes, 10);
  EXPECT_EQ(s.reduction->modal_derivatives, 2);
  EXPECT_FALSE(s.reduction->cubature_tolerance.has_value());
  EXPECT_TRUE(s.reduction->basis_cache.empty());  // no basis kept beside a scene of several muscles
  EXPECT_NE(error_of(two + "[reduction]\nmodes = 10\nbasis_cache = \"arm.basis\"\n")
                .find("basis_cache: is not supported in a scene of several muscles"),
            std::string::npos);
  EXPECT_EQ(error_of(two + "[reduction]\nmodes = 10\nbasis_cache = false\n"), "");
  // a cached clip of the full model is not the reduced one's, nor one basis' another's
  const scene::Scene full = scene::load_scene(write_scene(two));
  const scene::Scene other = scene::load_scene(write_scene(two + "[reduction]\nmodes = 12\nmodal_derivatives = 2\n"));
  EXPECT_NE(scene::trajectory_fingerprint(s), scene::trajectory_fingerprint(full));
  EXPECT_NE(scene::trajectory_fingerprint(s), scene::trajectory_fingerprint(other));
}
