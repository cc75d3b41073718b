#include "solve/snapshot_pod.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace myofem::solve {

Eigen::MatrixXd residual_pod(const SparseMatrix& mass, const MOrthonormalSet& basis, const Eigen::MatrixXd& snapshots,
                             double tolerance, int max_vectors) {
  const Eigen::Index n = snapshots.rows();
  if (snapshots.cols() == 0) return Eigen::MatrixXd(n, 0);
  const Eigen::MatrixXd mass_snapshots = mass * snapshots;
  // the largest singular value of S in the M inner product: the scale the tolerance is relative to
  const Eigen::MatrixXd gram = snapshots.transpose() * mass_snapshots;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> whole(gram, Eigen::EigenvaluesOnly);
  const double largest = std::max(0.0, whole.eigenvalues().maxCoeff());
  if (!(largest > 0.0)) return Eigen::MatrixXd(n, 0);

  Eigen::MatrixXd residual = snapshots;
  if (basis.vectors.cols() > 0) {
    // twice, as Gram-Schmidt: one pass leaves roundoff of the order of the snapshots in the basis
    for (int pass = 0; pass < 2; ++pass)
      residual -= basis.vectors * (basis.mass_vectors.transpose() * residual);
  }
  const Eigen::MatrixXd residual_gram = residual.transpose() * (mass * residual);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (residual_gram + residual_gram.transpose()));
  const Eigen::VectorXd& values = eigen.eigenvalues();  // ascending
  const double floor = tolerance * tolerance * largest;
  Eigen::Index kept = 0;
  for (Eigen::Index i = values.size() - 1; i >= 0 && kept < max_vectors && values[i] > floor; --i) ++kept;
  Eigen::MatrixXd out(n, kept);
  for (Eigen::Index k = 0; k < kept; ++k) {
    const Eigen::Index i = values.size() - 1 - k;
    out.col(k) = residual * eigen.eigenvectors().col(i) / std::sqrt(values[i]);
  }
  return out;
}

}  // namespace myofem::solve
