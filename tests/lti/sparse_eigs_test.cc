// Shift-invert Arnoldi on a sparse matrix with a low-rank update and the scan for the
// eigenvalues it does not see (synth/lti/sparse_eigs.h), against dense eigenvalues
// (lti::Poles of the summed matrix) and central differences.
#include "synth/lti/sparse_eigs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

#include "synth/lti/poles.h"
#include "tests/testing/central_difference.h"
#include "tests/testing/random_matrix.h"

namespace ftc::lti {
namespace {

// The nearest eigenvalue of `dense` to z, by distance.
double Distance(const Eigen::VectorXcd& dense, std::complex<double> z) {
  return (dense.array() - z).abs().minCoeff();
}

// A sparse matrix with a known spectrum: a 1-D diffusion stencil on n cells (real
// eigenvalues -2 + 2 cos(k pi / (n + 1)) + shift, clustered near the right end shift), one
// diagonal entry per value of `reals`, and a 2 x 2 block per pair (re, im) (eigenvalues
// re +- j im).
Eigen::SparseMatrix<double> StencilWithPairs(int n, double shift,
                                             const std::vector<std::complex<double>>& pairs,
                                             const std::vector<double>& reals = {}) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, -2.0 + shift);
    if (i > 0) t.emplace_back(i, i - 1, 1.0);
    if (i + 1 < n) t.emplace_back(i, i + 1, 1.0);
  }
  int k = n;
  for (double r : reals) {
    t.emplace_back(k, k, r);
    ++k;
  }
  for (const std::complex<double>& p : pairs) {
    t.emplace_back(k, k, p.real());
    t.emplace_back(k, k + 1, p.imag());
    t.emplace_back(k + 1, k, -p.imag());
    t.emplace_back(k + 1, k + 1, p.real());
    k += 2;
  }
  Eigen::SparseMatrix<double> A(k, k);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

TEST(SparseLowRankEigs, NearestEigenvaluesAndGradientMatchDense) {
  // A random sparse nonsymmetric 60 x 60 matrix with a rank-2 update: the wanted eigenvalues
  // nearest sigma agree with the dense ones (1e-8 relative to the spectral scale) and the
  // gradient of the rightmost one's real part with central differences of the dense abscissa
  // over those eigenvalues (h = 1e-6: O(h^2) plus rounding eps / h, asked 1e-5 relative).
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = 60;
  Eigen::MatrixXd A = testing::RandomNormal(rng, n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (uniform(rng) > 0.1 && i != j) A(i, j) = 0.0;
  A -= 3.0 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd L = testing::RandomNormal(rng, n, 2), R = testing::RandomNormal(rng, 3, n);
  Eigen::MatrixXd K(2, 3);
  K << 0.1, -0.2, 0.05, 0.3, 0.0, -0.1;
  const Eigen::SparseMatrix<double> As = A.sparseView(0.0, 0.0);
  const double sigma = 2.0;
  SparseEigsOptions o;
  o.wanted = 4;
  const SparseLowRankEigs eigs(As, L, R, sigma, o);
  const RightmostEigen e = eigs.Rightmost(K, true);
  ASSERT_TRUE(e.converged) << e.residual;
  Eigen::VectorXcd dense = Poles(A + L * K * R);
  std::vector<std::complex<double>> d(dense.data(), dense.data() + dense.size());
  std::sort(d.begin(), d.end(),
            [&](auto a, auto b) { return std::abs(a - sigma) < std::abs(b - sigma); });
  ASSERT_EQ(e.nearest.size(), 4u);
  double rightmost = -1e300;
  for (std::size_t k = 0; k < 4; ++k) {
    double nearest = 1e300;
    for (std::size_t q = 0; q < 4; ++q) nearest = std::min(nearest, std::abs(e.nearest[k] - d[q]));
    EXPECT_LE(nearest, 1e-8 * 10.0) << e.nearest[k];
    rightmost = std::max(rightmost, d[k].real());
  }
  EXPECT_NEAR(e.value.real(), rightmost, 1e-8);
  // The eigenvector pair.
  const Eigen::MatrixXcd Acl = (A + L * K * R).cast<std::complex<double>>();
  EXPECT_LE((Acl * e.right - e.value * e.right).norm(), 1e-8);
  EXPECT_LE((e.left.adjoint() * Acl - e.value * e.left.adjoint()).norm(), 1e-8);
  constexpr double h = 1e-6;
  auto alpha = [&](const Eigen::MatrixXd& k) { return eigs.Rightmost(k, false).value.real(); };
  const Eigen::MatrixXd fd = testing::CentralDifference(alpha, K, h);
  EXPECT_LE((e.gradient - fd).norm(), 1e-5 * fd.norm()) << e.gradient << "\n" << fd;
}

TEST(SparseLowRankEigs, ComplexShiftFindsTheEigenvaluesNearestIt) {
  // A pair 0.3 +- 40j beside a stencil of 80 real eigenvalues in (-4, 0): Arnoldi at the real
  // shift 1 does not see the pair among its 6 nearest, Arnoldi at 1 + 38j finds it first (and
  // to 1e-9 relative to |lambda|, the Ritz residual asked), with left and right eigenvectors
  // that satisfy the eigen-equations to 1e-8 and the gradient of a complex-shift
  // eigenvalue's real part matching central differences (h = 1e-6, asked 1e-5 relative).
  std::mt19937 rng(11u);
  const Eigen::SparseMatrix<double> A = StencilWithPairs(80, 0.0, {{0.3, 40.0}});
  const int n = static_cast<int>(A.rows());
  const Eigen::MatrixXd L = testing::RandomNormal(rng, n, 2), R = testing::RandomNormal(rng, 2, n);
  Eigen::MatrixXd K(2, 2);
  K << 0.01, -0.02, 0.015, 0.005;
  const Eigen::MatrixXd Acl = Eigen::MatrixXd(A) + L * K * R;
  const Eigen::VectorXcd dense = Poles(Acl);
  const SparseLowRankEigs real_shift(A, L, R, 1.0);
  for (const std::complex<double>& l : real_shift.Rightmost(K, false).nearest) {
    EXPECT_LT(std::abs(l.imag()), 1.0) << l;  // the pair is not among them
  }
  const SparseLowRankEigs eigs(A, L, R, std::complex<double>(1.0, 38.0));
  const RightmostEigen e = eigs.Rightmost(K, true);
  ASSERT_TRUE(e.converged) << e.residual;
  EXPECT_NEAR(e.value.imag(), 40.0, 1.0) << e.value;
  EXPECT_LE(Distance(dense, e.value), 1e-9 * std::abs(e.value)) << e.value;
  for (const std::complex<double>& l : e.nearest) {
    EXPECT_LE(Distance(dense, l), 1e-8 * std::max(1.0, std::abs(l))) << l;
  }
  const Eigen::MatrixXcd Ac = Acl.cast<std::complex<double>>();
  EXPECT_LE((Ac * e.right - e.value * e.right).norm(), 1e-8 * std::abs(e.value));
  EXPECT_LE((e.left.adjoint() * Ac - e.value * e.left.adjoint()).norm(), 1e-8 * std::abs(e.value));
  constexpr double h = 1e-6;
  const Eigen::MatrixXd fd = testing::CentralDifference(
      [&](const Eigen::MatrixXd& k) { return eigs.Rightmost(k, false).value.real(); }, K, h);
  EXPECT_LE((e.gradient - fd).norm(), 1e-5 * fd.norm()) << e.gradient << "\n" << fd;
}

TEST(SpectralRadiusBound, BoundsEveryEigenvalue) {
  // Property, 20 random sparse systems: max |lambda(A + L K R)| <= the bound (rounding aside:
  // asked without slack, the bound being an inequality between norms).
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 30;
    Eigen::MatrixXd A = testing::RandomNormal(rng, n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (uniform(rng) > 0.2) A(i, j) = 0.0;
    const Eigen::MatrixXd L = testing::RandomNormal(rng, n, 2),
                          R = testing::RandomNormal(rng, 3, n);
    const Eigen::MatrixXd K = 3.0 * testing::RandomNormal(rng, 2, 3);
    const double bound = SpectralRadiusBound(A.sparseView(0.0, 0.0), L, R, K);
    EXPECT_LE(Poles(A + L * K * R).array().abs().maxCoeff(), bound) << trial;
  }
}

TEST(ScanRightEigenvalues, FindsEveryUnstableEigenvalueOfSpreadSpectra) {
  // Property, 8 seeds: a stencil of 120 stable real eigenvalues clustered in (-4.1, -0.1),
  // one unstable real eigenvalue 0.4, and 1 to 3 unstable pairs re +- j im with re in
  // (0.05, 2) and im log-uniform in (2, 500), under a small rank-2 update. The scan (4 shifts
  // per decade) must find exactly the dense eigenvalues with Re > 0, each to 1e-8 relative, a
  // pair counted with its conjugate.
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int stopped_early = 0;
  for (int seed = 0; seed < 8; ++seed) {
    std::vector<std::complex<double>> pairs;
    const int count = 1 + seed % 3;
    for (int q = 0; q < count; ++q) {
      pairs.emplace_back(0.05 + 1.95 * uniform(rng), 2.0 * std::pow(250.0, uniform(rng)));
    }
    const Eigen::SparseMatrix<double> A = StencilWithPairs(120, -0.1, pairs, {0.4});
    const int n = static_cast<int>(A.rows());
    const Eigen::MatrixXd L = testing::RandomNormal(rng, n, 2),
                          R = testing::RandomNormal(rng, 2, n);
    const Eigen::MatrixXd K = 1e-3 * testing::RandomNormal(rng, 2, 2);
    const Eigen::VectorXcd dense = Poles(Eigen::MatrixXd(A) + L * K * R);
    int unstable = 0;
    for (Eigen::Index i = 0; i < dense.size(); ++i) unstable += dense(i).real() > 0.0 ? 1 : 0;
    ASSERT_EQ(unstable, 1 + 2 * count) << seed;  // the perturbation keeps every pair unstable
    const std::vector<ShiftedEigenvalue> found =
        ScanRightEigenvalues(A, L, R, K, 1.0, SpectralRadiusBound(A, L, R, K), 0.0, {});
    EXPECT_EQ(CountWithConjugates(found), unstable) << seed;
    for (const ShiftedEigenvalue& f : found) {
      EXPECT_GE(f.value.imag(), 0.0);
      EXPECT_LE(Distance(dense, f.value), 1e-8 * std::max(1.0, std::abs(f.value)))
          << seed << ": " << f.value;
    }
    // stop_after: the same scan, ended at the first shift that brings the count to 1 or more,
    // so its values are the first ones of the full scan.
    const std::vector<ShiftedEigenvalue> first =
        ScanRightEigenvalues(A, L, R, K, 1.0, SpectralRadiusBound(A, L, R, K), 0.0, {}, 4, 1);
    EXPECT_GE(CountWithConjugates(first), 1);
    ASSERT_LE(first.size(), found.size());
    for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i].value, found[i].value);
    stopped_early += first.size() < found.size() ? 1 : 0;
  }
  EXPECT_GT(stopped_early, 0);  // stop_after ended some scan before the end
}

TEST(ScanRightEigenvalues, UnconvergedRitzValuesAreNotReported) {
  // A diagonal of 400 stable eigenvalues spread like a heat equation's, -0.1 - 4000 (k/400)^2,
  // and one unstable eigenvalue 0.4, with Arnoldi capped at 40 steps. Far up the imaginary axis
  // (shifts j w, w in the thousands) the eigenvalues nearest a shift are nearly equidistant
  // from it and do not converge, and their Ritz values are inexact copies of 0.4 (off by more
  // than the tolerance of a repeat). The scan must report the one unstable eigenvalue, once,
  // to 1e-8.
  const int n = 401;
  std::vector<Eigen::Triplet<double>> t{{0, 0, 0.4}};
  for (int k = 1; k < n; ++k) t.emplace_back(k, k, -0.1 - 4000.0 * (k / 400.0) * (k / 400.0));
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  const Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, 1), R = Eigen::MatrixXd::Zero(1, n);
  const Eigen::MatrixXd K = Eigen::MatrixXd::Zero(1, 1);
  SparseEigsOptions o;
  o.krylov_dim = 20;
  o.max_krylov_dim = 40;
  const std::vector<ShiftedEigenvalue> found =
      ScanRightEigenvalues(A, L, R, K, 0.0, SpectralRadiusBound(A, L, R, K), 0.0, o);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].value.real(), 0.4, 1e-8);
  EXPECT_EQ(found[0].value.imag(), 0.0);
}

TEST(ScanRightEigenvalues, RejectsBadArguments) {
  const Eigen::SparseMatrix<double> A = StencilWithPairs(10, 0.0, {});
  const Eigen::MatrixXd L = Eigen::MatrixXd::Ones(10, 1), R = Eigen::MatrixXd::Ones(1, 10);
  const Eigen::MatrixXd K = Eigen::MatrixXd::Zero(1, 1);
  EXPECT_THROW(ScanRightEigenvalues(A, L, R, K, 1.0, 10.0, 0.0, {}, 0), std::invalid_argument);
  EXPECT_THROW(ScanRightEigenvalues(A, L, R, K, std::nan(""), 10.0, 0.0, {}),
               std::invalid_argument);
  EXPECT_THROW(ScanRightEigenvalues(A, L, R, K, 1.0, -1.0, 0.0, {}), std::invalid_argument);
  EXPECT_THROW(
      ScanRightEigenvalues(A, L, R, K, 1.0, std::numeric_limits<double>::infinity(), 0.0, {}),
      std::invalid_argument);
}

}  // namespace
}  // namespace ftc::lti
