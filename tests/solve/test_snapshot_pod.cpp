// solve/snapshot_pod.hpp: the POD of what a basis misses of its snapshots,
// against the snapshots' own construction: snapshots made of known
// M-orthonormal directions with known singular values, part of them in the
// basis already.

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <random>
#include <vector>

#include "solve/m_orthonormal.hpp"
#include "solve/snapshot_pod.hpp"

using namespace myofem;
using solve::SparseMatrix;

namespace {

/// A consistent-mass-like SPD matrix: tridiagonal, diagonally dominant.
SparseMatrix mass_matrix(int n) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, 2.0 + 0.1 * (i % 7));
    if (i + 1 < n) {
      entries.emplace_back(i, i + 1, 0.5);
      entries.emplace_back(i + 1, i, 0.5);
    }
  }
  SparseMatrix m(n, n);
  m.setFromTriplets(entries.begin(), entries.end());
  return m;
}

/// k random M-orthonormal directions.
solve::MOrthonormalSet directions(const SparseMatrix& mass, int k, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd columns(mass.rows(), k);
  for (Eigen::Index i = 0; i < columns.size(); ++i) columns.data()[i] = normal(random);
  solve::MOrthonormalSet set;
  solve::m_orthonormal_append(mass, columns, 1e-8, set);
  return set;
}

/// Snapshots U diag(sigma) W^T with W (m x k) random orthonormal columns.
Eigen::MatrixXd snapshots_of(const Eigen::MatrixXd& u, const Eigen::VectorXd& sigma, int m, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd w(m, sigma.size());
  for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = normal(random);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(w);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(m, sigma.size());
  return u * sigma.asDiagonal() * q.transpose();
}

}  // namespace

TEST(SnapshotPod, FindsTheDirectionsTheBasisMissesAboveTheTolerance) {
  const int n = 60, m = 12;
  const SparseMatrix mass = mass_matrix(n);
  const solve::MOrthonormalSet all = directions(mass, 4, 1);
  // singular values 1, 0.1, 1e-2, 1e-5: the first direction is in the basis
  const Eigen::Vector4d sigma(1.0, 0.1, 1e-2, 1e-5);
  const Eigen::MatrixXd snapshots = snapshots_of(all.vectors, sigma, m, 2);
  solve::MOrthonormalSet basis;
  basis.vectors = all.vectors.leftCols(1);
  basis.mass_vectors = all.mass_vectors.leftCols(1);

  const Eigen::MatrixXd pod = solve::residual_pod(mass, basis, snapshots, 1e-3);
  ASSERT_EQ(pod.cols(), 2);  // 0.1 and 1e-2 of the largest; 1e-5 is below 1e-3
  // M-orthonormal, M-orthogonal to the basis, largest first: +-the second and third directions
  const Eigen::MatrixXd gram = pod.transpose() * mass * pod;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(2, 2)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((basis.mass_vectors.transpose() * pod).cwiseAbs().maxCoeff(), 1e-12);
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(std::abs(all.mass_vectors.col(1 + k).dot(pod.col(k))), 1.0, 1e-9) << k;

  // with the POD vectors the basis reproduces the snapshots to the dropped singular value
  solve::MOrthonormalSet grown = basis;
  solve::m_orthonormal_append(mass, pod, 1e-8, grown);
  const Eigen::MatrixXd left = snapshots - grown.vectors * (grown.mass_vectors.transpose() * snapshots);
  const double residual = std::sqrt((left.transpose() * mass * left).trace());
  EXPECT_NEAR(residual, 1e-5, 1e-9);
  // and the one missed direction is what a tolerance below its value adds
  EXPECT_EQ(solve::residual_pod(mass, basis, snapshots, 1e-6).cols(), 3);
}

TEST(SnapshotPod, AddsNothingForSnapshotsInTheSpanOrNone) {
  const int n = 40;
  const SparseMatrix mass = mass_matrix(n);
  const solve::MOrthonormalSet basis = directions(mass, 3, 3);
  const Eigen::MatrixXd snapshots = snapshots_of(basis.vectors, Eigen::Vector3d(2.0, 1.0, 0.5), 8, 4);
  EXPECT_EQ(solve::residual_pod(mass, basis, snapshots, 1e-6).cols(), 0);
  EXPECT_EQ(solve::residual_pod(mass, basis, Eigen::MatrixXd(n, 0), 1e-6).cols(), 0);
  EXPECT_EQ(solve::residual_pod(mass, basis, Eigen::MatrixXd::Zero(n, 3), 1e-6).cols(), 0);
  // an empty basis: the snapshots' own POD, capped
  EXPECT_EQ(solve::residual_pod(mass, solve::MOrthonormalSet{Eigen::MatrixXd(n, 0), Eigen::MatrixXd(n, 0)}, snapshots,
                                1e-6, 2)
                .cols(),
            2);
}
