#pragma once
// Eigenvalues of a large sparse matrix with a low-rank update, A_cl = A + L K R (A nx x nx
// sparse, L nx x m, R p x nx, K m x p dense and small), nearest a shift sigma (real or
// complex), by shift-invert Arnoldi around one sparse LU of A - sigma I that does not depend
// on K:
//
//   Op = (A_cl - sigma I)^{-1} = N^{-1} - Y (I + K T)^{-1} K R N^{-1},
//        N = A - sigma I,  Y = N^{-1} L,  T = R Y     (Sherman-Morrison-Woodbury),
//   Op^H = N^{-H} - W (I + K^T T^H)^{-1} K^T L^H N^{-H},  W = N^{-H} R^T,
//
// so a new K costs an m x m solve per application and no factorisation (the factorisation, Y
// and W are made once in the constructor: m + p solves). Eigenvalues theta of Op are
// 1 / (lambda - sigma) for the eigenvalues lambda of A_cl, so the largest |theta| are the
// lambda nearest sigma; with a real sigma to the right of the spectrum they are the rightmost
// of those near the real axis.
//
// Method: Arnoldi with full reorthogonalisation (classical Gram-Schmidt, twice) from a fixed
// pseudo-random start, krylov_dim steps; the `wanted` Ritz values of largest |theta| and their
// residuals |h_{k+1,k}| |e_k^T s| (a Ritz pair (theta, x) with relative residual r satisfies
// |Op x - theta x| = r |theta|); if any wanted one is above `tolerance`, the Krylov dimension is
// doubled (up to max_krylov_dim) and the process rerun. The result is the rightmost of the
// wanted Ritz values with its right eigenvector and (on request) its left eigenvector, the
// Ritz vector of the Arnoldi process for Op^H whose Ritz value is nearest conj(theta).
//
// What this checks, honestly: the rightmost eigenvalue among the `wanted` eigenvalues of A_cl
// nearest sigma, to the residual reported. An eigenvalue farther from sigma than all of those
// (a complex pair with a large imaginary part, say: HF2D_IS3 under a gain that moves its
// unstable pole to 16.1 +- 43.7j while six stable eigenvalues lie within 8 of the shift 2.58)
// is not seen; ScanRightEigenvalues below looks for those. Arnoldi from one start vector can
// also miss an eigenvalue whose eigenvector is orthogonal to the Krylov space (not with a
// random start, in exact arithmetic, unless the eigenvalue is multiple). A dense eigenvalue
// computation (lti::Poles of the summed A_cl) is the check where nx allows it.
//
// Gradient: for a simple eigenvalue lambda with right and left eigenvectors x, y,
// d lambda = y^H L dK R x / (y^H x), so d Re(lambda) / dK_ij = Re(conj((L^H y)_i) (R x)_j /
// (y^H x)) (e.g. Lewis and Overton, "Eigenvalue optimization", Acta Numerica 5, 1996).

#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "synth/lti/numerical_error.h"
#include "synth/lti/umfpack_lu.h"

namespace ftc::lti {

struct SparseEigsOptions {
  int wanted = 6;            // eigenvalues nearest sigma that must converge
  int krylov_dim = 30;       // first Arnoldi length
  int max_krylov_dim = 240;  // doubling stops here (the result is then flagged unconverged)
  double tolerance = 1e-9;   // relative residual of each wanted Ritz pair
};

struct RightmostEigen {
  std::complex<double> value;                 // the rightmost wanted eigenvalue of A_cl
  Eigen::VectorXcd right;                     // unit right eigenvector
  Eigen::VectorXcd left;                      // unit left eigenvector (only with_left)
  Eigen::MatrixXd gradient;                   // d Re(value) / dK (m x p; only with_left)
  std::vector<std::complex<double>> nearest;  // the wanted eigenvalues, nearest sigma first
  std::vector<double> residuals;              // the relative residual of each of `nearest`
  double residual = 0.0;   // the largest relative residual among the wanted Ritz pairs
  bool converged = false;  // every wanted pair below tolerance
  int solves = 0;          // solves with N or N^H in this call
};

class SparseLowRankEigs {
 public:
  // Factorises A - sigma I (EvaluatedAtPole if singular, std::invalid_argument on bad sizes).
  SparseLowRankEigs(const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& L,
                    const Eigen::MatrixXd& R, std::complex<double> sigma,
                    const SparseEigsOptions& options = {});
  ~SparseLowRankEigs();
  SparseLowRankEigs(const SparseLowRankEigs&) = delete;
  SparseLowRankEigs& operator=(const SparseLowRankEigs&) = delete;

  // The rightmost of the wanted eigenvalues of A + L K R nearest sigma (above); with_left also
  // gives the left eigenvector and the gradient of its real part. std::invalid_argument for K
  // of the wrong size; EvaluatedAtPole when sigma is an eigenvalue of A_cl (singular I + K T).
  RightmostEigen Rightmost(const Eigen::MatrixXd& K, bool with_left) const;

  std::complex<double> sigma() const { return sigma_; }
  int size() const { return n_; }

 private:
  struct Arnoldi {
    Eigen::MatrixXcd basis;       // n x k, orthonormal
    Eigen::MatrixXcd hessenberg;  // k x k
    double last = 0.0;            // h_{k+1,k}
  };
  Arnoldi Run(const Eigen::MatrixXd& K, bool adjoint, int k, int& solves) const;

  int n_, m_, p_;
  std::complex<double> sigma_;
  SparseEigsOptions options_;
  std::unique_ptr<UmfpackComplexLu> lu_;
  Eigen::MatrixXcd L_, R_, Y_, W_, T_;
  Eigen::VectorXcd start_;
};

// An upper bound on the modulus of every eigenvalue of A + L K R:
//   |lambda| <= |A + L K R|_2 <= sqrt(|A|_1 |A|_inf) + |L|_F |K|_F |R|_F.
double SpectralRadiusBound(const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& L,
                           const Eigen::MatrixXd& R, const Eigen::MatrixXd& K);

// An eigenvalue found by ScanRightEigenvalues and the shift whose Arnoldi found it.
struct ShiftedEigenvalue {
  std::complex<double> value;  // of a conjugate pair, the member with Im >= 0
  std::complex<double> shift;
};

// The eigenvalues of A + L K R with real part above `threshold` among those nearest a set of
// shifts (SparseLowRankEigs::Rightmost's `nearest` at each): sigma itself, then
//
//   sigma + j w_k  and  sigma + w_k,   w_k = max(|sigma|, 1) 10^(k / per_decade),  k = 0, 1, ...
//
// while w_k <= radius (SpectralRadiusBound: no eigenvalue lies beyond it), that is a line of
// shifts parallel to the imaginary axis through sigma and one along the real axis right of
// it. An eigenvalue a + jb with a near sigma is then among the nearest of the shift whose
// w_k is within a factor 10^(1/(2 per_decade)) of b (for per_decade = 4, |w_k - b| <= 0.34 b,
// closer than any eigenvalue on the real axis left of sigma) unless `wanted` others crowd
// nearer. Only converged Ritz values count (relative residual at most options.tolerance): far
// from the spectrum, where the eigenvalues nearest a shift are nearly equidistant from it,
// Arnoldi may stop at max_krylov_dim with Ritz values that are inexact copies of an eigenvalue
// (off by more than a repeat) or no eigenvalue at all. A search, not a proof: it reports what
// it finds, and a caller that knows the count (the argument principle) can tell when something
// is still missing. Distinct values only (conjugates, and repeats within
// 1e-6 max(1, |lambda|, |shift|), are one; |Im| below 1e-8 of that scale is real), in the
// order found; the scan stops once the found values, each complex one counted with its
// conjugate, reach stop_after (0: scan every shift). A shift that is an eigenvalue
// (EvaluatedAtPole) is skipped. real_line false: the shifts sigma + j w_k only (eigenvalues
// near the line through sigma, e.g. the imaginary axis for sigma = 0).
std::vector<ShiftedEigenvalue> ScanRightEigenvalues(
    const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& L, const Eigen::MatrixXd& R,
    const Eigen::MatrixXd& K, double sigma, double radius, double threshold,
    const SparseEigsOptions& options, int per_decade = 4, int stop_after = 0,
    bool real_line = true);

// Each complex value counted with its conjugate.
int CountWithConjugates(const std::vector<ShiftedEigenvalue>& found);

}  // namespace ftc::lti
