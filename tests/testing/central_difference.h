#pragma once
// Central differences of a scalar function of a matrix, for gradient checks in tests:
//
//   D(i, j) = (f(X + h E_ij) - f(X - h E_ij)) / (2 h),
//
// whose error is O(h^2) plus the rounding of f, about eps |f| / h.
#include <Eigen/Dense>

namespace ftc::testing {

template <typename F>
Eigen::MatrixXd CentralDifference(F&& f, const Eigen::MatrixXd& X, double h) {
  Eigen::MatrixXd d(X.rows(), X.cols());
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      Eigen::MatrixXd plus = X, minus = X;
      plus(i, j) += h;
      minus(i, j) -= h;
      d(i, j) = (f(plus) - f(minus)) / (2.0 * h);
    }
  }
  return d;
}

}  // namespace ftc::testing
