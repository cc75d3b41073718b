// [[surface]] and [[collider]].

#include <gtest/gtest.h>

#include "scene/table_readers.hpp"
#include "table_fixture.hpp"

namespace {

using namespace myofem;
using namespace myofem::scene;
using namespace myofem::scene::testing;

const std::filesystem::path assets = MYOFEM_SOURCE_DIR "/assets";

Scene scene_with_mesh() {
  Scene scene;
  scene.mesh = two_bricks();
  return scene;
}

TEST(ReadSurface, AFileRelativeToTheSceneAndItsLook) {
  const Scene scene = scene_with_mesh();
  const auto surface = [&](TableReader& t) { return read_surface(t, assets, scene); };
  const SurfaceSpec s = read_whole("\nfile = \"frog_bone.obj\"\nname = \"bone\"\ncolor = [0.5, 0.5, 0.5]\nembedded = false\n"
                                   "scale = 0.1\ntolerance = 0.2\nspecular = 0.1",
                                   "[[surface]]", surface);
  EXPECT_EQ(s.file, (assets / "frog_bone.obj").string());
  EXPECT_EQ(s.line, 2);
  EXPECT_EQ(s.name, "bone");
  EXPECT_FALSE(s.embedded);
  EXPECT_DOUBLE_EQ(s.scale, 0.1);
  EXPECT_DOUBLE_EQ(s.tolerance, 0.2);
  const SurfaceSpec defaults = read_whole("file = \"frog_bone.obj\"", "[[surface]]", surface);
  EXPECT_TRUE(defaults.embedded);
  EXPECT_EQ(defaults.color, SurfaceSpec{}.color);
}

TEST(ReadSurface, RefusesMissingFilesTakenNamesAndUnknownBodies) {
  Scene scene = scene_with_mesh();
  scene.surfaces.push_back(SurfaceSpec{});
  scene.surfaces.back().name = "bone";
  const auto surface = [&](TableReader& t) { return read_surface(t, assets, scene); };
  EXPECT_TRUE(fails_with(failure_of("file = \"none.obj\"", "[[surface]]", surface), 1, "surface file '"));
  EXPECT_TRUE(fails_with(failure_of("file = \"frog_bone.obj\"\nname = \"bone\"", "[[surface]]", surface), 2,
                         "another [[surface]] is already named 'bone'"));
  EXPECT_TRUE(fails_with(failure_of("file = \"frog_bone.obj\"\nembedded = false\nbody = \"arm\"", "[[surface]]", surface), 3,
                         "no [joint] named 'arm'"));
  EXPECT_TRUE(fails_with(failure_of("file = \"frog_bone.obj\"\ncolor = [200, 0, 0]", "[[surface]]", surface), 2,
                         "must be three numbers in [0, 1]"));
}

TEST(ReadCollider, AShapeItsLawAndWhatCollides) {
  Scene scene = scene_with_mesh();
  const auto collider = [&](TableReader& t) { return read_collider(t, scene, assets); };
  const std::string sphere = "shape = \"sphere\"\ncenter = [0.0, 0.0, -1.0]\nradius = 0.5\nstiffness = 1e5\n";
  const ColliderSpec c = read_whole(sphere, "[[collider]]", collider);
  EXPECT_EQ(c.distance->shape(), "sphere");
  EXPECT_EQ(c.line, 1);
  EXPECT_DOUBLE_EQ(c.law.stiffness, 1e5);
  EXPECT_DOUBLE_EQ(c.law.margin, ColliderSpec{}.law.margin);
  EXPECT_EQ(static_cast<int>(c.nodes.size()), scene.mesh.num_nodes());  // every node by default
  EXPECT_EQ(c.name, "collider 1");
  EXPECT_NEAR(c.distance->evaluate(Eigen::Vector3d(0.0, 0.0, 0.0)).distance, 0.5, 1e-12);
  // the geometry hash follows the table, whatever its key order
  const ColliderSpec same = read_whole("stiffness = 1e5\nradius = 0.5\ncenter = [0.0, 0.0, -1.0]\nshape = \"sphere\"",
                                       "[[collider]]", collider);
  EXPECT_EQ(same.geometry_fingerprint, c.geometry_fingerprint);
  const ColliderSpec moved = read_whole(sphere + "translation = [0.0, 0.0, 0.1]", "[[collider]]", collider);
  EXPECT_NE(moved.geometry_fingerprint, c.geometry_fingerprint);
  EXPECT_NEAR(moved.distance->evaluate(Eigen::Vector3d(0.0, 0.0, 0.0)).distance, 0.4, 1e-12);

  scene.surfaces.push_back(SurfaceSpec{});
  scene.surfaces.back().name = "skin";
  const ColliderSpec named = read_whole(sphere + "name = \"ball\"\nnset = \"ZMIN\"\nsurfaces = [\"skin\", \"skin\"]\n"
                                                 "margin = 0.2\ndamping = 3.0",
                                        "[[collider]]", collider);
  EXPECT_EQ(named.name, "ball");
  EXPECT_EQ(named.nodes, *scene.mesh.find_node_set("ZMIN"));
  EXPECT_EQ(named.surfaces, std::vector<int>{0});  // once each
  EXPECT_DOUBLE_EQ(named.law.margin, 0.2);
  EXPECT_DOUBLE_EQ(named.damping, 3.0);
}

TEST(ReadCollider, RefusesUnknownShapesAndSurfaces) {
  Scene scene = scene_with_mesh();
  scene.surfaces.push_back(SurfaceSpec{});
  scene.surfaces.back().name = "bone";
  scene.surfaces.back().embedded = false;
  const auto collider = [&](TableReader& t) { return read_collider(t, scene, assets); };
  const std::string sphere = "shape = \"sphere\"\ncenter = [0.0, 0.0, -1.0]\nradius = 0.5\nstiffness = 1e5\n";
  EXPECT_TRUE(fails_with(failure_of("shape = \"cube\"", "[[collider]]", collider), 1,
                         "unknown shape 'cube' (known: plane, sphere, capsule, ellipsoid, mesh)"));
  EXPECT_TRUE(fails_with(failure_of(sphere + "surfaces = [\"skin\"]", "[[collider]]", collider), 5, "unknown surface 'skin'"));
  EXPECT_TRUE(fails_with(failure_of(sphere + "surfaces = [\"bone\"]", "[[collider]]", collider), 5,
                         "surface 'bone' is not embedded"));
  EXPECT_TRUE(fails_with(failure_of(sphere + "surfaces = [1]", "[[collider]]", collider), 5,
                         "must be an array of [[surface]] names"));
  EXPECT_TRUE(fails_with(failure_of(sphere + "margin = -1.0", "[[collider]]", collider), 5, "margin: must be >= 0"));
  EXPECT_TRUE(fails_with(failure_of("shape = \"mesh\"\nfile = \"none.obj\"\nstiffness = 1.0", "[[collider]]", collider), 2,
                         "collider mesh '"));
  EXPECT_TRUE(fails_with(failure_of("shape = \"capsule\"\na = [0.0, 0.0, 0.0]\nb = [0.0, 0.0, 0.0]\nradius = 1.0\n"
                                    "stiffness = 1.0",
                                    "[[collider]]", collider),
                         3, "must differ from a"));
}

}  // namespace
