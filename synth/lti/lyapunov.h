#pragma once
// Continuous-time algebraic Lyapunov equation
//
//     A^T X + X A = -Q                                                       (1)
//
// for X, given A (n x n) and Q (n x n). With Q = Q^T this is the paper's
// P A_ref + A_ref^T P = -Q (docs/errata.md: the transpose is misprinted there). Note the
// orientation: MATLAB's lyap(A, Q) solves A X + X A^T + Q = 0, so this function equals
// lyap(A', Q).
//
// Algorithm: Bartels & Stewart, "Solution of the matrix equation AX + XB = C",
// Comm. ACM 15(9):820-826, 1972, specialised to B = A^T as in LAPACK dtrsyl and SLICOT
// SB03MY. O(n^3) flops; see lyapunov.cc for the steps.
//
// Preconditions and errors (std::invalid_argument):
//   * A square, Q of the same size, every entry finite.
//   * (1) has a unique solution iff lambda_i(A) + lambda_j(A) != 0 for all i, j (the
//     operator X -> A^T X + X A has eigenvalues lambda_i + lambda_j). It is declared
//     singular, and rejected, when for some pair of diagonal blocks (k, l) of the real Schur
//     form the smallest singular value of the small Kronecker operator
//     Y -> T_kk^T Y + Y T_ll (|t_kk + t_ll| for two 1 x 1 blocks) is at most
//     kLyapunovSingularTol * ||A||_F. Below that the solution would be amplified by more
//     than 1e12 relative to the data, i.e. it carries no correct digit in double precision.
//     A = 0 (n > 0) is always singular.
//
// Symmetry: if Q is symmetric to within kLyapunovSymmetryTol (||Q - Q^T||_F <=
// kLyapunovSymmetryTol * ||Q||_F), the symmetric part of Q is used, only the upper block
// triangle of the transformed solution is computed (the lower follows by symmetry) and the
// returned X is exactly symmetric. Otherwise (1) is solved as a general Sylvester equation
// and X is in general not symmetric.
//
// If A is stable and Q is positive (semi)definite, X is positive (semi)definite; X is then the
// observability-type Gramian int_0^inf e^{A^T t} Q e^{A t} dt.

#include <Eigen/Dense>

namespace ftc::lti {

inline constexpr double kLyapunovSingularTol = 1e-12;
inline constexpr double kLyapunovSymmetryTol = 1e-10;

Eigen::MatrixXd SolveContinuousLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

}  // namespace ftc::lti
