// The rigid-body motions no restraint holds, against an independent count:
// the rank of the restraints applied to the six rigid modes written out on
// every DOF of the mesh (translations and rotations about the origin, no
// centroid or scaling), by a dense SVD. Also: each free motion found moves
// no restraint along its direction, the words name the free motions, and
// the answer does not change with the mesh's units, position or size.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <string>
#include <vector>

#include "fem/box_mesh.hpp"
#include "fem/mesh_parts.hpp"
#include "solve/rigid_motions.hpp"

using namespace myofem;
using solve::PointRestraint;

namespace {

using NodeMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct Body {
  NodeMatrix nodes;
  fem::MeshParts parts;
  std::vector<PointRestraint> restraints;

  void hold(int node, const Eigen::Vector3d& direction) {
    restraints.push_back({parts.part_of_node[static_cast<std::size_t>(node)], nodes.row(node).transpose(), direction});
  }
  void pin(int node) {
    for (int k = 0; k < 3; ++k) hold(node, Eigen::Vector3d::Unit(k));
  }
  std::vector<solve::FreeRigidMotions> free() const {
    return solve::unresisted_rigid_motions(nodes, parts.part_of_node, parts.num_parts(), restraints);
  }
};

Body box_body(const fem::Mesh& mesh) { return {mesh.nodes, fem::mesh_parts(mesh), {}}; }

/// 6 - rank of (restraint rows) x (rigid modes on all 3n DOFs), one part.
int reference_free_count(const Body& body) {
  const Eigen::Index n = body.nodes.rows();
  Eigen::MatrixXd modes = Eigen::MatrixXd::Zero(3 * n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d x = body.nodes.row(i).transpose();
    for (int k = 0; k < 3; ++k) {
      modes(3 * i + k, k) = 1.0;
      modes.block<3, 1>(3 * i, 3 + k) = Eigen::Vector3d::Unit(k).cross(x);
    }
  }
  if (body.restraints.empty()) return 6;
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(body.restraints.size()), 3 * n);
  for (std::size_t r = 0; r < body.restraints.size(); ++r) {
    // the node at the restraint's point
    Eigen::Index node = 0;
    (body.nodes.rowwise() - body.restraints[r].point.transpose()).rowwise().squaredNorm().minCoeff(&node);
    rows.block<1, 3>(static_cast<Eigen::Index>(r), 3 * node) = body.restraints[r].direction.normalized().transpose();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows * modes);
  svd.setThreshold(1e-8);
  return 6 - static_cast<int>(svd.rank());
}

/// Node index nearest a point.
int node_at(const Body& body, const Eigen::Vector3d& x) {
  Eigen::Index node = 0;
  (body.nodes.rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&node);
  return static_cast<int>(node);
}

void expect_restraints_unmoved(const Body& body, const solve::FreeRigidMotions& free) {
  for (int k = 0; k < free.count(); ++k)
    for (const auto& r : body.restraints)
      EXPECT_NEAR(free.displacement(k, r.point).dot(r.direction.normalized()), 0.0, 1e-9)
          << "motion " << k << " moves a restraint at " << r.point.transpose();
}

const fem::Mesh frog = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, 4}, {-0.5, -0.5, 0.0});

TEST(RigidMotions, NothingHoldsAFreeBody) {
  const Body body = box_body(frog);
  const auto free = body.free();
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].count(), 6);
  EXPECT_EQ(reference_free_count(body), 6);
  EXPECT_EQ(solve::describe_rigid_motions(free[0]), "translation along x, y, z and rotation about x, y, z");
}

TEST(RigidMotions, OnePinnedNodeLeavesTheRotationsAboutIt) {
  Body body = box_body(frog);
  body.pin(node_at(body, {0.5, -0.5, 6.0}));
  const auto free = body.free();
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].count(), 3);
  EXPECT_EQ(reference_free_count(body), 3);
  expect_restraints_unmoved(body, free[0]);
  EXPECT_EQ(solve::describe_rigid_motions(free[0]), "rotation about x, y, z through (0.5, -0.5, 6)");
}

TEST(RigidMotions, ALineOfNodesLeavesTheRotationAboutIt) {
  Body body = box_body(frog);
  // the edge x = y = -0.5 (corners and mid-edge nodes)
  for (int n = 0; n < body.nodes.rows(); ++n)
    if (body.nodes(n, 0) == -0.5 && body.nodes(n, 1) == -0.5) body.pin(n);
  ASSERT_EQ(body.restraints.size(), 3u * 9u);
  const auto free = body.free();
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].count(), 1);
  EXPECT_EQ(reference_free_count(body), 1);
  expect_restraints_unmoved(body, free[0]);
  EXPECT_EQ(solve::describe_rigid_motions(free[0]), "rotation about z through (-0.5, -0.5, 3)");
}

TEST(RigidMotions, ADiagonalLineNamesItsAxis) {
  Body body = box_body(frog);
  // the bottom face's diagonal from (-0.5, -0.5, 0) to (0.5, 0.5, 0): its two corners
  body.pin(node_at(body, {-0.5, -0.5, 0.0}));
  body.pin(node_at(body, {0.5, 0.5, 0.0}));
  const auto free = body.free();
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].count(), 1);
  EXPECT_EQ(reference_free_count(body), 1);
  EXPECT_EQ(solve::describe_rigid_motions(free[0]), "rotation about (0.7071, 0.7071, 0) through (0, 0, 0)");
}

TEST(RigidMotions, AFaceOrThreeNodesOffALineHoldIt) {
  Body face = box_body(frog);
  for (int n = 0; n < face.nodes.rows(); ++n)
    if (face.nodes(n, 2) == 0.0) face.pin(n);
  EXPECT_TRUE(face.free().empty());
  EXPECT_EQ(reference_free_count(face), 0);

  Body three = box_body(frog);
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(-0.5, -0.5, 0.0), Eigen::Vector3d(0.5, -0.5, 0.0),
                                   Eigen::Vector3d(-0.5, 0.5, 6.0)})
    three.pin(node_at(three, x));
  EXPECT_TRUE(three.free().empty());
}

TEST(RigidMotions, NormalRestraintsOnAPlaneLeaveTheSliding) {
  // a frictionless floor under the bottom face
  Body body = box_body(frog);
  for (int n = 0; n < body.nodes.rows(); ++n)
    if (body.nodes(n, 2) == 0.0) body.hold(n, Eigen::Vector3d::UnitZ());
  const auto free = body.free();
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].count(), 3);
  EXPECT_EQ(reference_free_count(body), 3);
  expect_restraints_unmoved(body, free[0]);
  EXPECT_EQ(solve::describe_rigid_motions(free[0]), "translation along x, y and rotation about z");
}

TEST(RigidMotions, NormalsOfASphereLeaveTheRotationsAboutItsCentre) {
  Body body = box_body(frog);
  const Eigen::Vector3d centre(0.0, 0.0, -2.0);
  for (int n = 0; n < body.nodes.rows(); ++n) body.hold(n, body.nodes.row(n).transpose() - centre);
  const auto free = body.free();
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].count(), 3);
  EXPECT_EQ(reference_free_count(body), 3);
  EXPECT_EQ(solve::describe_rigid_motions(free[0]), "rotation about x, y, z through (0, 0, -2)");
}

TEST(RigidMotions, AnswerIsFreeOfUnitsPositionAndSize) {
  for (const double scale : {1e-8, 1e-3, 1.0, 1e3, 1e8}) {
    const fem::Mesh mesh = fem::generate_box(scale * Eigen::Vector3d(1.0, 1.0, 6.0), {1, 1, 4},
                                             scale * Eigen::Vector3d(-0.5, -0.5, 0.0) + Eigen::Vector3d(1e3, 0, 0));
    Body line = box_body(mesh);
    for (int n = 0; n < line.nodes.rows(); ++n)
      if (line.nodes(n, 2) == 0.0 && std::abs(line.nodes(n, 1) - line.nodes(0, 1)) < 1e-3 * scale) line.pin(n);
    const auto free = line.free();
    ASSERT_EQ(free.size(), 1u) << scale;
    EXPECT_EQ(free[0].count(), 1) << scale;
    // many restraints change nothing: a face of a finer mesh holds it
    const fem::Mesh fine = fem::generate_box(scale * Eigen::Vector3d(1.0, 1.0, 6.0), {6, 6, 20});
    Body face = box_body(fine);
    for (int n = 0; n < face.nodes.rows(); ++n)
      if (face.nodes(n, 2) == 0.0) face.pin(n);
    EXPECT_TRUE(face.free().empty()) << scale;
  }
}

TEST(RigidMotions, NodesOffALineByMoreThanTheToleranceHoldIt) {
  // the middle node of three along z moved sideways by `offset` of the length
  for (const double offset : {1e-2, 1e-4}) {
    Body body = box_body(frog);
    body.pin(node_at(body, {-0.5, -0.5, 0.0}));
    body.pin(node_at(body, {-0.5, -0.5, 6.0}));
    body.restraints.push_back({0, Eigen::Vector3d(-0.5 + 6.0 * offset, -0.5, 3.0), Eigen::Vector3d::UnitY()});
    EXPECT_TRUE(body.free().empty()) << offset;
  }
  Body nearly = box_body(frog);
  nearly.pin(node_at(nearly, {-0.5, -0.5, 0.0}));
  nearly.pin(node_at(nearly, {-0.5, -0.5, 6.0}));
  nearly.restraints.push_back({0, Eigen::Vector3d(-0.5 + 6.0 * 1e-8, -0.5, 3.0), Eigen::Vector3d::UnitY()});
  const auto free = nearly.free();
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].count(), 1);
}

TEST(RigidMotions, EachPartOfAMeshMovesOnItsOwn) {
  // two blocks side by side, not sharing a node: holding one leaves the other free
  fem::Mesh a = fem::generate_box({1.0, 1.0, 1.0}, {1, 1, 1});
  const fem::Mesh b = fem::generate_box({1.0, 1.0, 1.0}, {1, 1, 1}, {2.0, 0.0, 0.0});
  const int offset = a.num_nodes();
  a.nodes.conservativeResize(offset + b.num_nodes(), 3);
  a.nodes.bottomRows(b.num_nodes()) = b.nodes;
  a.elements.conservativeResize(2, a.elements.cols());
  a.elements.row(1) = b.elements.row(0).array() + offset;
  Body body = box_body(a);
  ASSERT_EQ(body.parts.num_parts(), 2);
  for (int n = 0; n < offset; ++n)
    if (body.nodes(n, 2) == 0.0) body.pin(n);
  const auto free = body.free();
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].part, 1);
  EXPECT_EQ(free[0].count(), 6);
}

}  // namespace
