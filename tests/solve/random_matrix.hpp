#pragma once
/// @file random_matrix.hpp
/// A seeded matrix of standard normal entries, column by column, so that
/// the least-squares and cubature tests draw the same problems on every run.

#include <Eigen/Core>

#include <random>

namespace myofem::testing_support {

inline Eigen::MatrixXd random_matrix(int m, int n, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(m, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) a(i, j) = normal(generator);
  return a;
}

}  // namespace myofem::testing_support
