// [mesh] and the node and element sets other tables name.

#include <gtest/gtest.h>

#include "scene/mesh_sets.hpp"
#include "scene/table_readers.hpp"
#include "table_fixture.hpp"

namespace {

using namespace myofem;
using namespace myofem::scene;
using namespace myofem::scene::testing;

const auto read_in = [](const std::filesystem::path& dir) {
  return [dir](TableReader& t) { return read_mesh(t, dir); };
};

TEST(ReadMesh, GeneratesABoxOfTwentyNodeBricks) {
  const fem::Mesh mesh =
      read_whole("generator = \"box\"\nsize = [1.0, 2.0, 6.0]\ndivisions = [1, 2, 4]\norigin = [0.0, 0.0, 1.0]", "[mesh]",
                 read_in("."));
  EXPECT_EQ(mesh.num_elements(), 8);
  EXPECT_EQ(mesh.source_file, "scene.toml");  // generated: its source is the scene
  EXPECT_DOUBLE_EQ(mesh.nodes.col(2).minCoeff(), 1.0);
  EXPECT_DOUBLE_EQ(mesh.nodes.col(2).maxCoeff(), 7.0);
}

TEST(ReadMesh, ReadsADeckRelativeToTheScene) {
  const fem::Mesh mesh = read_whole("file = \"block_mesh.inp\"", "[mesh]", read_in(MYOFEM_TEST_DATA_DIR "/ccx"));
  EXPECT_GT(mesh.num_elements(), 0);
  EXPECT_EQ(mesh.source_file, MYOFEM_TEST_DATA_DIR "/ccx/block_mesh.inp");
}

TEST(ReadMesh, RefusesWhatItCannotBuild) {
  EXPECT_TRUE(fails_with(failure_of("\nfile = \"none.inp\"", "[mesh]", read_in("/nowhere")), 2,
                         "[mesh] file: mesh file '/nowhere/none.inp' does not exist"));
  EXPECT_TRUE(fails_with(failure_of("size = [1.0, 1.0, 1.0]", "[mesh]", read_in(".")), 1,
                         "give a mesh file or generator = \"box\""));
  EXPECT_TRUE(fails_with(failure_of("generator = \"sphere\"", "[mesh]", read_in(".")), 1, "unknown generator 'sphere'"));
  const std::string box = "generator = \"box\"\nsize = [1.0, 1.0, 1.0]\n";
  EXPECT_TRUE(fails_with(failure_of(box + "divisions = [1, 2.5, 1]", "[mesh]", read_in(".")), 3, "three whole numbers"));
  EXPECT_TRUE(fails_with(failure_of(box + "divisions = [1000, 1000, 1]", "[mesh]", read_in(".")), 3,
                         "1000000 bricks in all; at most 200000"));
  EXPECT_TRUE(fails_with(failure_of("generator = \"box\"\nsize = [1.0, 0.0, 1.0]\ndivisions = [1, 1, 1]", "[mesh]",
                                    read_in(".")),
                         2, "every edge length must be > 0"));
  EXPECT_TRUE(fails_with(failure_of(box + "divisions = [1, 1, 1]\nspacing = 2", "[mesh]", read_in(".")), 4,
                         "unknown key 'spacing' in [mesh]"));
}

TEST(MeshSets, NamedNodeAndElementSets) {
  const fem::Mesh mesh = two_bricks();
  const auto nodes = [&](TableReader& t) { return node_set(mesh, t); };
  EXPECT_EQ(read_whole("nset = \"ZMAX\"", "[[fixed]]", nodes), *mesh.find_node_set("ZMAX"));
  EXPECT_TRUE(fails_with(failure_of("nset = \"TOP\"", "[[fixed]]", nodes), 1, "unknown node set 'TOP'"));
  const auto elements = [&](TableReader& t) { return element_set(mesh, t, "elements"); };
  EXPECT_EQ(read_whole("", "[muscle]", elements), (std::vector<int>{0, 1}));  // absent: all
  EXPECT_EQ(read_whole("elements = \"EALL\"", "[muscle]", elements), (std::vector<int>{0, 1}));
  EXPECT_TRUE(fails_with(failure_of("elements = \"BELLY\"", "[muscle]", elements), 1, "unknown element set 'BELLY'"));
}

}  // namespace
