#pragma once
// Seeded random matrices for tests and benchmarks: entries N(0, 1), drawn row by row, so a
// (seed, sizes) pair always gives the same matrix.
#include <Eigen/Dense>

#include <random>

namespace ftc::testing {

inline Eigen::MatrixXd RandomNormal(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) M(i, j) = normal(rng);
  return M;
}

}  // namespace ftc::testing
