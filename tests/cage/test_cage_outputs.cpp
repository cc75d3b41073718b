// What `myofem cage` makes from a cage: the sized muscle, the bones' node
// sets, the scene (read back by the scene loader), the report and the cache.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "cage/bone_attachment.hpp"
#include "cage/cage_cache.hpp"
#include "cage/cage_job.hpp"
#include "cage/cage_report.hpp"
#include "cage/deck_writer.hpp"
#include "cage/muscle_sizing.hpp"
#include "cage/scene_writer.hpp"
#include "embed/surface_embedding.hpp"
#include "scene/scene.hpp"
#include "tests/cage/mesh_shapes.hpp"
#include "tests/cage/test_surfaces.hpp"
#include "util/errors.hpp"

namespace myofem::cage {
namespace {

namespace fs = std::filesystem;

/// A scratch directory of this test, removed afterwards.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name) {
    dir = fs::temp_directory_path() / ("myofem_cage_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string path(const std::string& file) const { return (dir / file).string(); }
};

TEST(MuscleSizing, TheFrogGetsThePapersNumbersBack) {
  // the frog: 6 cm long, 1 x 1 cm, so PCSA 1 cm^2
  EXPECT_DOUBLE_EQ(max_isometric_force(6.0, 6.0), 2.77e5);
  EXPECT_DOUBLE_EQ(scaled_youngs_modulus(6.0), 1000.0);
  double mass, stiffness;
  scaled_damping(6.0, mass, stiffness);
  EXPECT_DOUBLE_EQ(mass, 2.0);
  EXPECT_DOUBLE_EQ(stiffness, 3e-3);  // ten times the frog clip's
  // four times as long: twice the period, the damping ratio of every mode kept
  scaled_damping(24.0, mass, stiffness);
  EXPECT_DOUBLE_EQ(mass, 1.0);
  EXPECT_DOUBLE_EQ(stiffness, 6e-3);
  EXPECT_DOUBLE_EQ(max_isometric_force(24.0 * 14.0, 24.0), 14.0 * 2.77e5);  // F0 = sigma A
}

TEST(BoneAttachment, NamesAreCleanUpperCaseAndUnique) {
  EXPECT_EQ(node_set_name("bones/humerus.stl", {}), "HUMERUS");
  EXPECT_EQ(node_set_name("FMA23130.stl", {}), "FMA23130");
  EXPECT_EQ(node_set_name("2nd bone-left.obj", {}), "_2ND_BONE_LEFT");
  EXPECT_EQ(node_set_name("origin.obj", {"ORIGIN", "INSERTION"}), "ORIGIN_2");
}

TEST(BoneAttachment, TheNodesNearTheBoneAndTheWayToIt) {
  // a sphere of radius 1 below the cage's lowest nodes
  const Cage cage = build_cage(testing::spindle(6.0, 1.0), "spindle.obj");
  const embed::TriangleMesh bone = testing::icosphere(3, 1.0, Eigen::Vector3d(0.0, 0.0, -1.5));
  const BoneAttachment a = attach_to_bone(cage.mesh, bone, 0.6, "BALL", "ball.obj");
  ASSERT_FALSE(a.nodes.empty());
  for (int n = 0; n < cage.mesh.num_nodes(); ++n) {
    const double d = (cage.mesh.nodes.row(n).transpose() - Eigen::Vector3d(0, 0, -1.5)).norm() - 1.0;
    const bool in = std::find(a.nodes.begin(), a.nodes.end(), n) != a.nodes.end();
    if (std::abs(d - 0.6) > 0.01) {  // the tessellation's chords aside
      EXPECT_EQ(in, d < 0.6) << n;
    }
  }
  EXPECT_LT(a.direction.z(), -0.9);
}

TEST(CageJob, OptionParsersTakeWhatTheyShouldAndNameTheOptionOtherwise) {
  EXPECT_EQ(parse_bricks("2x3x8", "--bricks"), Eigen::Vector3i(2, 3, 8));
  EXPECT_EQ(parse_bricks(" 1 X1x 40", "--bricks"), Eigen::Vector3i(1, 1, 40));
  for (const char* bad : {"2x2", "2x2x2x2", "0x1x1", "1.5x1x1", "axbxc", "9x1x1", "1x1x41", ""}) {
    try {
      parse_bricks(bad, "--bricks");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, "--bricks");
    }
  }
  EXPECT_LT((parse_direction("0, 3,4", "--fiber-direction") - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 1e-15);
  EXPECT_THROW(parse_direction("0,0,0", "--fiber-direction"), InputError);
  EXPECT_THROW(parse_direction("1,nan,0", "--fiber-direction"), InputError);
  const AttachmentSpec plain = parse_attachment("bone.obj", "--attach");
  EXPECT_EQ(plain.file, "bone.obj");
  EXPECT_FALSE(plain.distance);
  const AttachmentSpec near = parse_attachment("c:bones/a:b.stl:0.75", "--attach");
  EXPECT_EQ(near.file, "c:bones/a:b.stl");
  EXPECT_DOUBLE_EQ(*near.distance, 0.75);
  EXPECT_THROW(parse_attachment("bone.obj:-1", "--attach"), InputError);
  EXPECT_THROW(parse_attachment(":0.5", "--attach"), InputError);
  EXPECT_DOUBLE_EQ(length_unit("mm", "--unit").to_cm, 0.1);
  EXPECT_DOUBLE_EQ(length_unit("m", "--unit").to_cm, 100.0);
  EXPECT_THROW(length_unit("inch", "--unit"), InputError);
}

/// The job's surface and bone as OBJ files in `scratch` (mm), and the job.
CageJob spindle_job(const Scratch& scratch, bool with_bone) {
  testing::write_obj(testing::transformed(testing::spindle(8.0, 1.2), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 10.0),
                     scratch.path("muscle.obj"));
  CageJob job;
  job.surface = scratch.path("muscle.obj");
  job.unit = length_unit("mm", "--unit");
  if (with_bone) {
    testing::write_obj(testing::icosphere(2, 8.0, Eigen::Vector3d(0.0, 0.0, 88.0)), scratch.path("knee.obj"));  // mm
    job.attachments.push_back({scratch.path("knee.obj"), 0.5});
  }
  return job;
}

TEST(SceneWriter, TheSceneLoadsRunsWhatItSaysAndCommentsEveryValue) {
  const Scratch scratch("scene");
  CageJob job = spindle_job(scratch, true);
  const CagedMuscle muscle = run_cage_job(job);
  ASSERT_EQ(muscle.bones.size(), 1u);
  EXPECT_EQ(muscle.bones[0].nset, "KNEE");
  {
    std::ofstream deck(scratch.path("cage.inp"));
    write_deck(muscle.cage.mesh, {"test"}, muscle_set, deck);
    std::ofstream scene(scratch.path("scene.toml"));
    scene << cage_scene(muscle, job, {"cage.inp", "muscle.obj", {"knee.obj"}, "muscle.obj"});
  }
  const scene::Scene scene = scene::load_scene(scratch.path("scene.toml"));
  const SceneNumbers n = scene_numbers(muscle);
  EXPECT_EQ(scene.mesh.num_nodes(), muscle.cage.mesh.num_nodes());
  EXPECT_EQ(scene.material_model, scene::MaterialModel::linear);
  EXPECT_NEAR(scene.material.youngs_modulus, 1000.0 * n.fiber_length / 6.0, 1e-5 * scene.material.youngs_modulus);  // 6 digits
  EXPECT_NEAR(n.fiber_length, 8.0, 0.02);
  ASSERT_TRUE(scene.muscle);
  // F0 = sigma V / L, the spindle's closed-form volume pi R^2 L / 2
  EXPECT_NEAR(scene.muscle->max_isometric_force, 2.77e5 * (M_PI * 1.44 * 8.0 / 2.0) / 8.0, 0.01 * scene.muscle->max_isometric_force);
  EXPECT_NEAR(scene.gravity.norm(), 980.0, 1e-3);
  EXPECT_NEAR(scene.gravity.dot(Eigen::Vector3d::UnitZ()), 0.0, 1e-3);  // across the line of action
  ASSERT_EQ(scene.tendons.size(), 3u);
  EXPECT_EQ(scene.tendons[2].name, "KNEE");
  EXPECT_EQ(scene.measured_tendon, 1);
  EXPECT_GT(scene.tendons[0].direction.z(), 0.999);  // ORIGIN up the axis
  ASSERT_EQ(scene.surfaces.size(), 2u);
  EXPECT_DOUBLE_EQ(scene.surfaces[0].scale, 0.1);
  EXPECT_FALSE(scene.surfaces[1].embedded);
  // the surface embeds with no vertex outside
  const embed::TriangleMesh surface = embed::load_surface(scene.surfaces[0].file, scene.surfaces[0].scale);
  EXPECT_EQ(embed::SurfaceEmbedding::embed(scene.mesh, surface, 0.0, "muscle").num_outside(), 0);
  // every value has a comment
  std::istringstream text(cage_scene(muscle, job, {"cage.inp", "muscle.obj", {"knee.obj"}, "muscle.obj"}));
  for (std::string line; std::getline(text, line);)
    if (line.find(" = ") != std::string::npos && line[0] != '#') {
      EXPECT_NE(line.find("  # "), std::string::npos) << line;
    }
}

TEST(CageReport, IsOneJsonObjectWithTheCountsAndMeasures) {
  const Scratch scratch("report");
  const CageJob job = spindle_job(scratch, false);
  const CagedMuscle muscle = run_cage_job(job);
  const std::string json = cage_report(muscle, job);
  EXPECT_EQ(json.find('\n'), std::string::npos);
  EXPECT_EQ(json.front(), '{');
  EXPECT_EQ(json.back(), '}');
  for (const char* key : {"\"nodes\": ", "\"elements\": ", "\"volume_ratio\": ", "\"worst_scaled_jacobian\": ",
                          "\"build_seconds\": ", "\"vertices_outside\": 0", "\"ORIGIN\": "})
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
  EXPECT_EQ(json_string("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\"");
}

TEST(CageCache, ASecondLoadReadsTheDeckAndAChangedSurfaceRebuildsIt) {
  const Scratch scratch("cache");
  CageJob job = spindle_job(scratch, false);
  const std::string cache = scratch.path("scene.cage.inp");
  const CachedCage first = cached_cage(job, cache);
  EXPECT_TRUE(first.rebuilt);
  ASSERT_TRUE(fs::exists(cache));
  const CachedCage second = cached_cage(job, cache);
  EXPECT_FALSE(second.rebuilt);
  EXPECT_EQ(second.mesh.nodes, first.mesh.nodes);
  EXPECT_EQ(second.mesh.elements, first.mesh.elements);
  EXPECT_EQ(second.mesh.node_sets, first.mesh.node_sets);
  // other options: another key
  const std::uint64_t key = cage_key(job);
  job.options.bricks = Eigen::Vector3i(1, 1, 4);
  EXPECT_NE(cage_key(job), key);
  EXPECT_TRUE(cached_cage(job, cache).rebuilt);
  // the same file with one byte changed: another key
  job.options.bricks.reset();
  std::ofstream(job.surface, std::ios::app) << "# changed\n";
  EXPECT_NE(cage_key(job), key);
}

}  // namespace
}  // namespace myofem::cage
