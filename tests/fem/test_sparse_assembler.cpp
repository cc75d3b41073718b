// The free-DOF sparsity pattern and scatter against independent references:
// the pattern of Eigen's setFromTriplets over every element DOF pair, and K
// and M scattered into a dense matrix element by element, with fixed DOFs
// inside nodes (not only whole nodes) and a node in no element.

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "fem/element_matrices.hpp"
#include "fem/linear_elastic.hpp"

using namespace myofem;
using fem::SparseMatrix;

namespace {

// a 2 x 1 x 3 box with an extra node no element uses, its x and z at ZMIN
// fixed (y free), and everything of the extra node fixed but z
struct Problem {
  fem::Mesh mesh;
  std::vector<int> fixed;
};

Problem problem() {
  Problem p;
  p.mesh = fem::generate_box({2.0, 1.0, 3.0}, {2, 1, 3});
  const int extra = p.mesh.num_nodes();
  p.mesh.nodes.conservativeResize(extra + 1, 3);
  p.mesh.nodes.row(extra) << 9.0, 9.0, 9.0;
  p.mesh.node_ids.push_back(100000);
  for (int node : p.mesh.node_sets.at("ZMIN")) {
    p.fixed.push_back(3 * node + 0);
    p.fixed.push_back(3 * node + 2);
  }
  p.fixed.push_back(3 * extra + 0);
  p.fixed.push_back(3 * extra + 1);
  return p;
}

// the element's free DOF indices, computed here from the DofMap
std::vector<int> element_dofs(const fem::Mesh& mesh, const fem::DofMap& dofs, int e) {
  std::vector<int> out;
  for (int a = 0; a < fem::hex20::num_nodes; ++a)
    for (int d = 0; d < 3; ++d) out.push_back(dofs.free_index(3 * mesh.elements(e, a) + d));
  return out;
}

void expect_same_structure(const SparseMatrix& a, const SparseMatrix& b) {
  ASSERT_TRUE(a.isCompressed());
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  ASSERT_EQ(a.nonZeros(), b.nonZeros());
  for (Eigen::Index j = 0; j <= a.outerSize(); ++j) ASSERT_EQ(a.outerIndexPtr()[j], b.outerIndexPtr()[j]) << j;
  for (Eigen::Index k = 0; k < a.nonZeros(); ++k) ASSERT_EQ(a.innerIndexPtr()[k], b.innerIndexPtr()[k]) << k;
}

}  // namespace

TEST(SparseAssembler, PatternIsEveryElementDofPairSortedByColumn) {
  const Problem p = problem();
  const fem::DofMap dofs(p.mesh.num_nodes(), p.fixed);
  const fem::SparseAssembler assembler(p.mesh, dofs);
  std::vector<Eigen::Triplet<double, int>> triplets;
  for (int e = 0; e < p.mesh.num_elements(); ++e) {
    const auto ed = element_dofs(p.mesh, dofs, e);
    for (int i : ed)
      for (int j : ed)
        if (i >= 0 && j >= 0) triplets.emplace_back(i, j, 0.0);
  }
  SparseMatrix reference(dofs.num_free(), dofs.num_free());
  reference.setFromTriplets(triplets.begin(), triplets.end());
  reference.makeCompressed();

  const SparseMatrix zero = assembler.zero_matrix();
  expect_same_structure(zero, reference);
  EXPECT_EQ(Eigen::Map<const Eigen::VectorXd>(zero.valuePtr(), zero.nonZeros()).cwiseAbs().maxCoeff(), 0.0);
  // the unused node's free z has an empty column and row
  const int lonely = dofs.free_index(3 * (p.mesh.num_nodes() - 1) + 2);
  ASSERT_GE(lonely, 0);
  EXPECT_EQ(zero.outerIndexPtr()[lonely + 1] - zero.outerIndexPtr()[lonely], 0);
}

TEST(SparseAssembler, StiffnessAndMassEqualDenseScatterOfTheElementMatrices) {
  const Problem p = problem();
  const fem::MaterialConstants material{1000.0, 0.3, 1.04};
  const fem::ElasticBody body(p.mesh, material, p.fixed);
  const int n = body.dofs().num_free();
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n), m = Eigen::MatrixXd::Zero(n, n);
  const auto elasticity = fem::isotropic_elasticity(material.youngs_modulus, material.poisson_ratio);
  fem::hex20::ElementMatrix ke, me;
  for (int e = 0; e < p.mesh.num_elements(); ++e) {
    fem::element_stiffness(body.shapes(e), elasticity, ke);
    fem::element_consistent_mass(body.shapes(e), material.density, me);
    const auto ed = element_dofs(p.mesh, body.dofs(), e);
    for (int j = 0; j < fem::hex20::num_dofs; ++j)
      for (int i = 0; i < fem::hex20::num_dofs; ++i)
        if (ed[i] >= 0 && ed[j] >= 0) {
          k(ed[i], ed[j]) += ke(i, j);
          m(ed[i], ed[j]) += me(i, j);
        }
  }
  // the same sums in the same element order: equal to the last bit
  EXPECT_EQ((Eigen::MatrixXd(body.stiffness()) - k).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((Eigen::MatrixXd(body.consistent_mass()) - m).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SparseAssembler, LumpedMassMatrixIsTheDiagonalInTheStiffnessPattern) {
  const Problem p = problem();
  const fem::ElasticBody body(p.mesh, {1000.0, 0.3, 1.04}, p.fixed);
  const SparseMatrix lumped = body.lumped_mass_matrix();
  expect_same_structure(lumped, body.stiffness());
  const Eigen::VectorXd diagonal = body.lumped_mass();
  const Eigen::MatrixXd dense(lumped);
  EXPECT_EQ((dense - Eigen::MatrixXd(diagonal.asDiagonal())).cwiseAbs().maxCoeff(), 0.0);
  // every free DOF of an element carries mass; the unused node's z none (and has no slot)
  const int lonely = body.dofs().free_index(3 * (p.mesh.num_nodes() - 1) + 2);
  for (int i = 0; i < diagonal.size(); ++i) {
    if (i == lonely) continue;
    EXPECT_GT(diagonal[i], 0.0) << i;
  }
  EXPECT_EQ(diagonal[lonely], 0.0);
}
