#pragma once
// Moore-Penrose pseudo-inverse (the paper's eq. 5, u = B_CA^+ v), from the singular value
// decomposition A = U S V^T:
//
//     A^+ = V S^+ U^T,   S^+_kk = 1 / s_k for s_k > tol, 0 otherwise,
//     tol = kPseudoInverseRankTol * max(rows, cols) * s_max      (the usual LAPACK/NumPy choice)
//
// It satisfies the four Penrose conditions A A^+ A = A, A^+ A A^+ = A^+, (A A^+)^T = A A^+,
// (A^+ A)^T = A^+ A (tests/airframe/pseudo_inverse_test.cc). Two-sided Jacobi SVD
// (Eigen::JacobiSVD): the most accurate choice for the small matrices of an allocation.

#include <Eigen/Dense>

namespace ftc::airframe {

inline constexpr double kPseudoInverseRankTol = 1e-15;  // x max dimension x s_max

Eigen::MatrixXd PseudoInverse(const Eigen::MatrixXd& a);

// Numerical rank with the same threshold as PseudoInverse.
int NumericalRank(const Eigen::MatrixXd& a);

}  // namespace ftc::airframe
