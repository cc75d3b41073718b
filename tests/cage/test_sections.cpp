// Cross-sections: sampled with the winding number, fitted with quadrilaterals, oriented.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cage/section_fit.hpp"
#include "cage/section_sampling.hpp"
#include "cage/section_twist.hpp"
#include "cage/winding_number.hpp"
#include "tests/cage/test_surfaces.hpp"

namespace myofem::cage {
namespace {

std::vector<Eigen::Vector2d> ellipse(double a, double b, double angle = 0.0, int n = 360,
                                     const Eigen::Vector2d& centre = Eigen::Vector2d::Zero()) {
  std::vector<Eigen::Vector2d> p;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * M_PI * k / n;
    const Eigen::Vector2d q(a * std::cos(t), b * std::sin(t));
    p.push_back(centre + Eigen::Vector2d(std::cos(angle) * q[0] - std::sin(angle) * q[1],
                                         std::sin(angle) * q[0] + std::cos(angle) * q[1]));
  }
  return p;
}

TEST(SectionSampling, ASliceOfACylinderHasItsAreaCentroidAndMoments) {
  // an elliptic cylinder 1.5 x 0.5 along z, its centre at (1, 2)
  const embed::TriangleMesh tube = testing::tube_surface([](double t) { return Eigen::Vector3d(1.0, 2.0, 10.0 * t); },
                                                         [](double) { return testing::TubeSection{1.5, 0.5}; }, 20, 96,
                                                         Eigen::Vector3d::UnitX());
  const WindingNumber w(tube.vertices, tube.triangles);
  const PlaneGrid grid = grid_over(Eigen::Vector3d(1.0, 2.0, 5.0), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector2d(-2, -1), Eigen::Vector2d(2, 1), 200);
  const SectionMoments m = section_moments(inside_cells(w, grid), grid);
  EXPECT_NEAR(m.area, M_PI * 1.5 * 0.5, 0.02);
  EXPECT_LT(m.centroid.norm(), 0.01);
  EXPECT_NEAR(m.covariance(0, 0), 1.5 * 1.5 / 4.0, 0.01);  // an ellipse's: a^2 / 4
  EXPECT_NEAR(m.covariance(1, 1), 0.5 * 0.5 / 4.0, 0.005);
  EXPECT_NEAR(m.covariance(0, 1), 0.0, 1e-3);
}

TEST(SectionSampling, TheConnectedPartKeepsTheSectionAtTheSeedAndItsNearNeighbours) {
  PlaneGrid grid = grid_over(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                             Eigen::Vector2d(0, 0), Eigen::Vector2d(30, 1), 30);
  std::vector<char> inside(static_cast<std::size_t>(grid.num_u * grid.num_v), 0);
  // runs of cells: a far one (the other arm of a bent muscle), the seed's, a near one (a second head)
  for (int i : {0, 1, 14, 15, 16, 19, 20, 21}) inside[i] = 1;
  const std::vector<char> part = connected_part(inside, grid, Eigen::Vector2d(15.2, 0.5));
  const SectionMoments m = section_moments(part, grid);
  EXPECT_EQ(m.num_cells, 6);
  EXPECT_NEAR(m.centroid[0], 18.0, 1e-12);
}

TEST(SectionSampling, OverlappingShellsCountTwiceWhereTheyOverlap) {
  embed::TriangleMesh a = testing::tube_surface([](double t) { return Eigen::Vector3d(-0.5, 0.0, 10.0 * t); },
                                                [](double) { return testing::TubeSection{1.0, 1.0}; }, 10, 64,
                                                Eigen::Vector3d::UnitX());
  embed::TriangleMesh both = a;
  both.vertices.resize(2 * a.num_vertices(), 3);
  both.vertices << a.vertices, (a.vertices.rowwise() + Eigen::RowVector3d(1.0, 0.0, 0.0));
  both.triangles.resize(2 * a.num_triangles(), 3);
  both.triangles << a.triangles, (a.triangles.array() + a.num_vertices()).matrix();
  const WindingNumber w(both.vertices, both.triangles);
  const PlaneGrid grid = grid_over(Eigen::Vector3d(0, 0, 5), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector2d(-2, -1.2), Eigen::Vector2d(2, 1.2), 200);
  const SectionMoments m = section_moments(inside_cells(w, grid), grid);
  // two unit discs 1 apart: union 2 pi - lens, lens = 2 acos(1/2) - sqrt(3)/2
  const double lens = 2.0 * std::acos(0.5) - std::sqrt(3.0) / 2.0;
  EXPECT_NEAR(m.area, 2.0 * M_PI - lens, 0.03);
  EXPECT_NEAR(m.covered_cells * grid.cell * grid.cell, 2.0 * M_PI, 0.03);
}

TEST(SectionSampling, AFlatSectionGetsCellsAcrossItsThickness) {
  const PlaneGrid grid = adaptive_grid(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                       Eigen::Vector2d(-3, -0.05), Eigen::Vector2d(3, 0.05));
  EXPECT_GE(grid.num_v, 3);
  EXPECT_LE(grid.num_u, 160);
}

TEST(SectionFit, EveryPointEndsInsideAndTheQuadrilateralsStayGood) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    // random blobs: ellipses, crescents, two lobes
    std::vector<Eigen::Vector2d> points;
    const int kind = trial % 3;
    if (kind == 0) points = ellipse(0.5 + 3.0 * u(random), 0.3 + u(random), 3.0 * u(random));
    if (kind == 1)
      for (int k = 0; k < 300; ++k) {
        const double t = M_PI * k / 299.0, r = 2.0 + 0.4 * std::sin(7.0 * t);
        points.emplace_back(r * std::cos(t), r * std::sin(t) - 1.0);
        points.emplace_back(0.7 * r * std::cos(t), 0.7 * r * std::sin(t) - 1.0);
      }
    if (kind == 2) {
      points = ellipse(0.8, 0.5, 0.3, 200, Eigen::Vector2d(-1.5, 0.2));
      const auto other = ellipse(0.6, 0.6, 0.0, 200, Eigen::Vector2d(1.4, -0.3));
      points.insert(points.end(), other.begin(), other.end());
    }
    SectionFitOptions o;
    o.num_a = 1 + trial % 4;
    o.num_b = 1 + (trial / 4) % 3;
    o.margin = 0.03;
    o.min_quality = 0.5;
    const SectionLattice lattice = fit_section(points, o);
    const std::vector<Eigen::Vector2d> outline = section_outline(lattice, 32);
    for (const auto& p : points) EXPECT_TRUE(polygon_contains(outline, p)) << trial << " " << p.transpose();
    EXPECT_GE(section_quality(lattice), 0.5 - 1e-9) << trial;
  }
}

TEST(SectionFit, AnEllipseIsFittedTighterThanItsBox) {
  for (int across : {1, 2, 3}) {
    SectionFitOptions o;
    o.num_a = across;
    o.num_b = 1;
    o.margin = 0.0;
    const SectionLattice lattice = fit_section(ellipse(2.0, 1.0), o);
    const double area = section_area(lattice);
    EXPECT_GT(area, M_PI * 2.0);
    EXPECT_LT(area, 0.92 * 8.0) << across;  // the box is 8
  }
}

TEST(SectionFit, AnEmptySectionGetsTheLeastBoxAtItsCentre) {
  SectionFitOptions o;
  o.min_half_extent = Eigen::Vector2d(0.3, 0.2);
  o.empty_centre = Eigen::Vector2d(1.0, -1.0);
  const SectionLattice lattice = fit_section({}, o);
  EXPECT_NEAR(section_area(lattice), 4.0 * 0.3 * 0.2, 1e-2);
  EXPECT_LT((lattice.centre - o.empty_centre).norm(), 1e-12);
}

TEST(SectionTwist, TheHullsPrincipalDirectionIsTheEllipsesMajorAxis) {
  const SectionOrientation o = section_orientation(ellipse(3.0, 1.0, 0.4, 72, Eigen::Vector2d(2, -1)));
  EXPECT_NEAR(std::remainder(o.angle - 0.4, M_PI), 0.0, 1e-3);
  EXPECT_NEAR(o.anisotropy, 1.0 - 1.0 / 9.0, 2e-3);
  EXPECT_NEAR(section_orientation(ellipse(1.0, 1.0)).anisotropy, 0.0, 1e-3);
  EXPECT_EQ(convex_hull({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.2, 0.7}}).size(), 4u);
}

TEST(SectionTwist, ALinearTurnPassesAndDirectionsUnwrapModPi) {
  std::vector<SectionOrientation> levels;
  for (int j = 0; j < 9; ++j) {
    const double angle = 0.3 * j;  // 2.4 rad in all: beyond pi / 2, so the unwrapping matters
    levels.push_back({std::remainder(angle, M_PI), 0.8, 1.0});
  }
  levels[4].anisotropy = 0.0;  // a round one in the middle: interpolated
  const std::vector<double> twist = smooth_twist(levels);
  for (int j = 0; j < 9; ++j) EXPECT_NEAR(twist[j], 0.3 * j, 0.05) << j;  // the prior's pull is small
  EXPECT_NEAR(smooth_twist(levels, 1.0, 0.0)[8], 2.4, 0.01);            // and without it, nearly none
  // a single, small, barely elongated tip does not turn a round muscle's frame
  std::vector<SectionOrientation> round(9, SectionOrientation{0.0, 0.02, 1.0});
  round[0] = {1.4, 0.2, 0.02};
  for (double t : smooth_twist(round)) EXPECT_LT(std::abs(t), 0.3);
  // round sections everywhere: no twist
  for (auto& l : levels) l.anisotropy = 0.05;
  for (double t : smooth_twist(levels)) EXPECT_EQ(t, 0.0);
}

}  // namespace
}  // namespace myofem::cage
