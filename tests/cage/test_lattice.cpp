// The cage's lattice: its C3D20 mesh, the quality measures, the deck, the
// locator, the push that lets it out, the levels' points and the containment.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "cage/cage_containment.hpp"
#include "cage/cage_lattice.hpp"
#include "cage/cage_locator.hpp"
#include "cage/deck_writer.hpp"
#include "cage/element_quality.hpp"
#include "cage/lattice_push.hpp"
#include "cage/level_points.hpp"
#include "cage/section_twist.hpp"
#include "embed/point_location.hpp"
#include "fem/box_mesh.hpp"
#include "fem/inp_reader.hpp"

namespace myofem::cage {
namespace {

/// A lattice of rectangular sections (half-widths ha x hb) along a centreline.
CageLattice rectangles(int a, int b, int c, double length, double ha, double hb) {
  CageLattice lattice;
  lattice.num_a = a;
  lattice.num_b = b;
  lattice.num_c = c;
  for (int j = 0; j <= 2 * c; ++j) {
    lattice.level_s.push_back(length * j / (2.0 * c));
    SectionLattice s;
    s.num_a = a;
    s.num_b = b;
    s.nodes.resize(static_cast<std::size_t>(s.num_i() * s.num_k()));
    for (int k = 0; k < s.num_k(); ++k)
      for (int i = 0; i < s.num_i(); ++i) s.at(i, k) = Eigen::Vector2d(-ha + 2.0 * ha * i / (2 * a), -hb + 2.0 * hb * k / (2 * b));
    lattice.levels.push_back(s);
  }
  return lattice;
}

SweepFrame straight(double length) {
  Eigen::Matrix<double, Eigen::Dynamic, 3> p(2, 3);
  p << 0, 0, 0, 0, 0, length;
  return SweepFrame(Centreline(p), Eigen::Vector3d::UnitX());
}

SweepFrame arc(double radius, double angle) {
  Eigen::Matrix<double, Eigen::Dynamic, 3> p(65, 3);
  for (int i = 0; i < 65; ++i) {
    const double t = angle * i / 64.0;
    p.row(i) << radius * std::cos(t), radius * std::sin(t), 0.0;
  }
  return SweepFrame(Centreline(p), Eigen::Vector3d::UnitZ());
}

TEST(ElementQuality, ABoxIsPerfectAShearedOneIsCosOfItsShearAndAnInvertedOneNegative) {
  const fem::Mesh box = fem::generate_box(Eigen::Vector3d(2, 1, 3), Eigen::Vector3i(1, 1, 1));
  ElementQuality q = element_quality(box.element_coords(0));
  EXPECT_NEAR(q.min_scaled_jacobian, 1.0, 1e-12);
  EXPECT_NEAR(q.volume, 6.0, 1e-12);
  EXPECT_NEAR(q.min_determinant, 6.0 / 8.0, 1e-12);
  // x += tan(30 deg) z: the zeta edges lean 30 degrees
  fem::hex20::NodeCoords sheared = box.element_coords(0);
  for (int n = 0; n < fem::hex20::num_nodes; ++n) sheared(n, 0) += std::tan(M_PI / 6.0) * sheared(n, 2);
  q = element_quality(sheared);
  EXPECT_NEAR(q.min_scaled_jacobian, std::cos(M_PI / 6.0), 1e-12);
  EXPECT_NEAR(q.volume, 6.0, 1e-12);
  fem::hex20::NodeCoords mirrored = box.element_coords(0);
  mirrored.col(0) *= -1.0;
  EXPECT_LT(element_quality(mirrored).min_determinant, 0.0);
}

TEST(CageLattice, AStraightLatticeIsTheBoxMesh) {
  const CageLattice lattice = rectangles(2, 3, 4, 8.0, 1.0, 1.5);
  const fem::Mesh cage = cage_mesh(lattice, straight(8.0));
  const fem::Mesh box = fem::generate_box(Eigen::Vector3d(2, 3, 8), Eigen::Vector3i(2, 3, 4), Eigen::Vector3d(-1, -1.5, 0));
  ASSERT_EQ(cage.num_nodes(), box.num_nodes());
  ASSERT_EQ(cage.num_elements(), box.num_elements());
  // the same elements: each element's nodes at the box element's positions
  for (int e = 0; e < cage.num_elements(); ++e)
    EXPECT_LT((cage.element_coords(e) - box.element_coords(e)).cwiseAbs().maxCoeff(), 1e-12) << e;
  EXPECT_EQ(cage.find_node_set(origin_set)->size(), box.find_node_set("ZMAX")->size());
  EXPECT_EQ(cage.find_node_set(insertion_set)->size(), box.find_node_set("ZMIN")->size());
  EXPECT_EQ(cage.find_element_set(muscle_set)->size(), 24u);
  const MeshQuality q = mesh_quality(cage);
  EXPECT_NEAR(q.volume, 2.0 * 3.0 * 8.0, 1e-9);
  EXPECT_NEAR(q.min_scaled_jacobian, 1.0, 1e-12);
}

TEST(CageLattice, OnAnArcTheMidEdgeNodesLieOnTheArcs) {
  const CageLattice lattice = rectangles(1, 1, 3, 0.5 * M_PI * 5.0, 0.5, 0.5);
  const fem::Mesh cage = cage_mesh(lattice, arc(5.0, 0.5 * M_PI));
  // every node of the centre plane z = 0... the nodes at b = 0 lie at radius 5 +- 0.5 (or 5)
  for (int n = 0; n < cage.num_nodes(); ++n) {
    const double r = std::hypot(cage.nodes(n, 0), cage.nodes(n, 1));
    EXPECT_TRUE(std::abs(r - 5.0) < 1e-3 || std::abs(r - 5.5) < 1e-3 || std::abs(r - 4.5) < 1e-3) << r;
  }
  // the bricks' volume is that of the bent prism: (pi / 2) 5 x 1 x 1
  EXPECT_NEAR(mesh_quality(cage).volume, 0.5 * M_PI * 5.0, 2e-3);
  EXPECT_GT(mesh_quality(cage).min_scaled_jacobian, 0.8);
}

TEST(DeckWriter, ADeckReadBackIsTheMeshThatWasWritten) {
  CageLattice lattice = rectangles(2, 1, 3, 6.0, 0.8, 0.4);
  fem::Mesh cage = cage_mesh(lattice, arc(7.0, 0.8));
  cage.node_sets["BONE"] = {0, 5, 9};
  const std::string path = (std::filesystem::temp_directory_path() / ("cage_deck_" + std::to_string(::getpid()) + ".inp")).string();
  {
    std::ofstream out(path);
    write_deck(cage, {"a test deck"}, muscle_set, out);
  }
  const fem::Mesh back = fem::read_inp(path);
  std::ifstream text(path);
  std::string line;
  std::getline(text, line);
  std::getline(text, line);
  ASSERT_EQ(line, "*NODE");
  // ccx reads 20 characters of a number
  for (int n = 0; n < cage.num_nodes() && std::getline(text, line); ++n) {
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) EXPECT_LE(field.size(), 21u) << line;  // with the space
  }
  std::filesystem::remove(path);
  ASSERT_EQ(back.num_nodes(), cage.num_nodes());
  fem::Mesh rounded = cage;
  round_to_deck(rounded);
  EXPECT_EQ(back.nodes, rounded.nodes);  // exactly the deck's numbers
  EXPECT_LT((back.nodes - cage.nodes).cwiseAbs().maxCoeff(), 1e-13 * cage.nodes.cwiseAbs().maxCoeff());
  EXPECT_EQ(back.elements, cage.elements);
  EXPECT_EQ(back.node_ids, cage.node_ids);
  EXPECT_EQ(back.node_sets, cage.node_sets);
  EXPECT_EQ(back.element_sets, cage.element_sets);
}

TEST(DeckWriter, NumbersFitInTwentyCharactersAndReadBackAsTheirDeckNumbers) {
  for (double x : {0.0, 1.0, -0.5, 8.9589779684518092e-05, -1.2345678901234567e-07, 123456.78901234567, 1.0 / 3.0, -1e-300}) {
    const std::string text = deck_text(x);
    EXPECT_LE(text.size(), 20u) << text;
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), deck_number(x));
    EXPECT_NEAR(deck_number(x), x, 1e-13 * std::abs(x) + 1e-300) << text;  // 14 digits at least
  }
  EXPECT_EQ(deck_text(0.25), "0.25");
}

TEST(CageLocator, AgreesWithTheGeneralSearchInsideAndOut) {
  const CageLattice lattice = rectangles(2, 2, 4, 6.0, 0.8, 0.5);
  const SweepFrame frame = arc(6.0, 1.0).twisted([](double s) { return 0.1 * s; });
  const fem::Mesh cage = cage_mesh(lattice, frame);
  const CageLocator locator(cage, lattice);
  const embed::PointLocator general(cage);
  std::mt19937 random(2);
  std::uniform_real_distribution<double> s(-0.5, 6.5), a(-1.1, 1.1), b(-0.7, 0.7);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d tube(s(random), a(random), b(random));
    const Eigen::Vector3d point = frame.to_world(tube);
    const CageLocator::Location fast = locator.locate(point, frame.to_tube(point));
    const embed::MeshLocation slow = general.locate(point, 0.0);
    ASSERT_EQ(fast.inside, slow.inside) << tube.transpose();
    if (!fast.inside) EXPECT_NEAR(fast.distance, slow.distance, 1e-6 + 0.05 * slow.distance) << tube.transpose();
    inside += fast.inside;
  }
  EXPECT_GT(inside, 500);
}

TEST(LatticePush, APointOutsideIsInsideAfterThePushAndTheOutlineOnlyMovesOut) {
  CageLattice lattice = rectangles(2, 1, 3, 6.0, 1.0, 0.5);
  const SweepFrame frame = straight(6.0);
  const Eigen::Vector3d point(0.3, 0.62, 2.2);  // above the top face b = 0.5
  const CageLattice before = lattice;
  fem::Mesh cage = cage_mesh(lattice, frame);
  embed::PointLocator locator(cage);
  embed::MeshLocation at = locator.locate(point, 0.0);
  ASSERT_FALSE(at.inside);
  push_lattice_out(lattice, {{at.element, at.xi, at.distance}});
  cage = cage_mesh(lattice, frame);
  EXPECT_TRUE(embed::PointLocator(cage).locate(point, 0.0).inside);
  // the outline's nodes move out (the inner ones follow them)
  for (std::size_t j = 0; j < lattice.levels.size(); ++j) {
    const SectionLattice &now = lattice.levels[j], &was = before.levels[j];
    for (int k = 0; k < now.num_k(); ++k)
      for (int i = 0; i < now.num_i(); ++i)
        if (i == 0 || k == 0 || i + 1 == now.num_i() || k + 1 == now.num_k())
          EXPECT_GE(now.at(i, k).norm(), was.at(i, k).norm() - 1e-12);
  }
  EXPECT_GT(mesh_quality(cage).min_scaled_jacobian, 0.4);
}

}  // namespace
}  // namespace myofem::cage

namespace myofem::cage {
namespace {

TEST(LevelPoints, EachLevelGetsTheSurfacesSectionThereWhateverItsVertexSpacing) {
  // a coarse cylinder of radius 1 along z: rings 2 cm apart, levels 0.5 cm apart
  std::vector<Eigen::Vector3d> tube;
  embed::SurfaceTriangles triangles(2 * 12 * 4, 3);
  for (int r = 0; r < 5; ++r)
    for (int k = 0; k < 12; ++k) tube.emplace_back(2.0 * r, std::cos(2 * M_PI * k / 12), std::sin(2 * M_PI * k / 12));
  int row = 0;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 12; ++k) {
      const int a = 12 * r + k, b = 12 * r + (k + 1) % 12;
      triangles.row(row++) << a, b, b + 12;
      triangles.row(row++) << a, b + 12, a + 12;
    }
  const LevelPoints levels = level_points(tube, triangles, 0.0, 8.0, 17, 0.3);
  ASSERT_EQ(levels.level_s.size(), 17u);
  for (std::size_t j = 0; j < 17; ++j) {
    ASSERT_GE(levels.points[j].size(), 12u) << j;  // every level cuts the ring of edges (or holds a ring)
    for (const auto& p : levels.points[j]) EXPECT_LE(p.norm(), 1.0 + 1e-12);
  }
  const std::vector<Eigen::Vector2d> least = least_half_extents(levels, 0.2, 1.0);
  EXPECT_NEAR(least[0][0], 1.0, 0.05);  // every level as wide as the others: the slope keeps it so
}

TEST(LevelPoints, TheLeastSectionsKeepTheOutlinesSlopeGentle) {
  LevelPoints levels;
  levels.level_s = {0.0, 0.5, 1.0, 1.5, 2.0};
  levels.points = {{}, {{-0.1, -0.1}, {0.1, 0.1}}, {{-2.0, -1.0}, {2.0, 1.0}}, {{-1.0, -0.5}, {1.0, 0.5}}, {}};
  const std::vector<Eigen::Vector2d> least = least_half_extents(levels, 0.1, 1.0);
  EXPECT_NEAR(least[1][0], 1.5, 1e-12);  // 2 less 1 x 0.5
  EXPECT_NEAR(least[0][0], 1.0, 1e-12);
  EXPECT_NEAR(least[4][1], 0.1, 1e-12);  // the fraction of the widest (1 - 2 x 1 is less)
  EXPECT_NEAR(least[2][0], 2.0, 1e-12);
}

TEST(SectionTwist, BetweenLevelsTheTwistIsLinearAndBeyondThemConstant) {
  const std::function<double(double)> twist = twist_between_levels({0.0, 1.0, 3.0}, {0.0, 0.5, -0.5});
  EXPECT_DOUBLE_EQ(twist(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(twist(0.5), 0.25);
  EXPECT_DOUBLE_EQ(twist(2.0), 0.0);
  EXPECT_DOUBLE_EQ(twist(9.0), -0.5);
  EXPECT_LT((in_turned_frame(Eigen::Vector2d(1.0, 0.0), M_PI / 2.0) - Eigen::Vector2d(0.0, -1.0)).norm(), 1e-15);
}

TEST(CageContainment, PointsOutsideATooSmallCageEndInside) {
  CageLattice lattice = rectangles(2, 2, 3, 6.0, 0.6, 0.6);
  const SweepFrame frame = straight(6.0);
  // points on a cylinder of radius 0.8 around the 1.2 x 1.2 cage's axis
  std::vector<Eigen::Vector3d> points, tube;
  for (int i = 0; i < 200; ++i) {
    const double a = 0.37 * i, z = 0.2 + 5.6 * (i % 23) / 22.0;
    points.emplace_back(0.8 * std::cos(a), 0.8 * std::sin(a), z);
    tube.push_back(frame.to_tube(points.back()));
  }
  const Containment held = hold_points(lattice, frame, points, tube, 8);
  EXPECT_EQ(held.num_outside, 0);
  EXPECT_GT(held.num_pushes, 0);
  const embed::PointLocator locator(held.mesh);
  for (const auto& p : points) EXPECT_TRUE(locator.locate(p, 0.0).inside) << p.transpose();
  EXPECT_GT(mesh_quality(held.mesh).min_scaled_jacobian, 0.3);
}

}  // namespace
}  // namespace myofem::cage
