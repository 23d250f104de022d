// SparseFrequencyResponse and SparseHinfNorm (synth/lti/sparse_*.h) against the dense path
// (FrequencyResponse, HinfNorm of SparseLowRankSystem::ToDense) on small random sparse systems
// with a rank-2 update; the medium COMPleib plants are in tests/benchmark/sparse_lft_plant_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>

#include "synth/lti/frequency_response.h"
#include "synth/lti/hinf_norm.h"
#include "synth/lti/sparse_frequency_response.h"
#include "synth/lti/sparse_hinf_norm.h"
#include "tests/testing/random_matrix.h"

namespace ftc::lti {
namespace {

// Tolerances: sparse LU and dense Hessenberg solves agree to rounding times the condition of
// jwI - A_cl (below 1e3 here); the Lanczos value stops at relative residual 1e-10; the sampled
// norm is asked for 1e-6 relative agreement with the exact one.
constexpr double kResponseRel = 1e-10;
constexpr double kAdjointRel = 1e-12;
constexpr double kSigmaRel = 1e-9;
constexpr double kNormRel = 1e-6;

// A random sparse stable system: A with about `density` of its entries N(0, 1), shifted so that
// the spectral abscissa of A + L P is -0.2; B, C, D sparse; L, R, P, Q dense N(0, 1) / 2.
SparseLowRankSystem RandomSystem(int n, int nu, int ny, int r, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto sparse = [&](int rows, int cols) {
    Eigen::MatrixXd M = testing::RandomNormal(rng, rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        if (uniform(rng) > density) M(i, j) = 0.0;
    return M;
  };
  SparseLowRankSystem s;
  Eigen::MatrixXd A = sparse(n, n);
  s.L = 0.5 * testing::RandomNormal(rng, n, r);
  s.P = 0.5 * testing::RandomNormal(rng, r, n);
  s.R = 0.5 * testing::RandomNormal(rng, ny, r);
  s.Q = 0.5 * testing::RandomNormal(rng, r, nu);
  const double abscissa = (A + s.L * s.P).eigenvalues().real().maxCoeff();
  A -= (abscissa + 0.2) * Eigen::MatrixXd::Identity(n, n);
  s.A = A.sparseView(0.0, 0.0);
  s.B = sparse(n, nu).sparseView(0.0, 0.0);
  s.C = sparse(ny, n).sparseView(0.0, 0.0);
  s.D = sparse(ny, nu).sparseView(0.0, 0.0);
  return s;
}

TEST(SparseFrequencyResponse, MatchesDenseResponse) {
  const SparseLowRankSystem sys = RandomSystem(40, 30, 25, 2, 0.1, 1u);
  SparseFrequencyResponse fr(sys);
  const FrequencyResponse dense(sys.ToDense());
  for (double w : {0.0, 0.01, 0.3, 1.0, 7.0, 100.0}) {
    fr.Factor(w);
    const Eigen::MatrixXcd G = fr.Matrix();
    const Eigen::MatrixXcd Gd = dense.AtFrequency(w);
    EXPECT_LE((G - Gd).norm(), kResponseRel * Gd.norm()) << "w = " << w;
  }
}

TEST(SparseFrequencyResponse, ApplyAdjointIsTheAdjoint) {
  const SparseLowRankSystem sys = RandomSystem(40, 30, 25, 2, 0.1, 2u);
  SparseFrequencyResponse fr(sys);
  fr.Factor(0.7);
  std::mt19937 rng(3u);
  const Eigen::VectorXcd v = testing::RandomNormal(rng, 30, 1).cast<std::complex<double>>() +
                             std::complex<double>(0, 1) * testing::RandomNormal(rng, 30, 1);
  const Eigen::VectorXcd u = testing::RandomNormal(rng, 25, 1).cast<std::complex<double>>();
  const Eigen::VectorXcd gv = fr.Apply(v), ghu = fr.ApplyAdjoint(u);
  // <G v, u> = <v, G^H u>
  EXPECT_LE(std::abs(u.dot(gv) - ghu.dot(v)), kAdjointRel * gv.norm() * u.norm() * 10.0);
}

TEST(SparseFrequencyResponse, LanczosMatchesDenseSvdAndIsALowerBound) {
  const SparseLowRankSystem sys = RandomSystem(60, 40, 35, 2, 0.08, 4u);
  SparseFrequencyResponse fr(sys);  // min(nu, ny) = 35 > dense_max_dim: Lanczos
  const FrequencyResponse dense(sys.ToDense());
  for (double w : {0.0, 0.2, 1.5, 20.0}) {
    const SingularTriple t = fr.MaxSingularTriple(w);
    const double exact = MaxSingularValue(dense.AtFrequency(w));
    EXPECT_GT(t.iterations, 0);
    EXPECT_NEAR(t.sigma, exact, kSigmaRel * exact) << "w = " << w;
    EXPECT_LE(t.sigma, exact * (1.0 + 1e-13)) << "w = " << w;  // Ritz values interlace
    // The triple: G v = sigma u with unit u, v.
    fr.Factor(w);
    EXPECT_LE((fr.Apply(t.v) - t.sigma * t.u).norm(), kSigmaRel * exact);
    EXPECT_NEAR(t.u.norm(), 1.0, 1e-12);
  }
}

TEST(SparseFrequencyResponse, DensePathForFewInputs) {
  const SparseLowRankSystem sys = RandomSystem(30, 3, 20, 2, 0.15, 5u);
  SparseFrequencyResponse fr(sys);
  const FrequencyResponse dense(sys.ToDense());
  const SingularTriple t = fr.MaxSingularTriple(2.0);
  EXPECT_EQ(t.iterations, 0);
  const double exact = MaxSingularValue(dense.AtFrequency(2.0));
  EXPECT_NEAR(t.sigma, exact, kSigmaRel * exact);
}

TEST(SparseFrequencyResponse, PoleOnTheAxisThrows) {
  // A = diag(-1, 0, -2): jw = 0 is an eigenvalue of A (no update).
  SparseLowRankSystem s;
  Eigen::MatrixXd A = Eigen::Vector3d(-1.0, 0.0, -2.0).asDiagonal();
  s.A = A.sparseView(0.0, 0.0);
  s.B = Eigen::MatrixXd::Ones(3, 1).sparseView(0.0, 0.0);
  s.C = Eigen::MatrixXd::Ones(1, 3).sparseView(0.0, 0.0);
  s.D = Eigen::SparseMatrix<double>(1, 1);
  s.L.resize(3, 0);
  s.R.resize(1, 0);
  s.P.resize(0, 3);
  s.Q.resize(0, 1);
  SparseFrequencyResponse fr(s);
  EXPECT_THROW(fr.Factor(0.0), EvaluatedAtPole);  // a pole: the user's system, not a bug
  fr.Factor(1.0);                                 // elsewhere G = 1/(j+1) + 1/j + 1/(j+2)
  const std::complex<double> j(0.0, 1.0);
  const std::complex<double> g = 1.0 / (j + 1.0) + 1.0 / j + 1.0 / (j + 2.0);
  EXPECT_LE(std::abs(fr.Matrix()(0, 0) - g), 1e-15 * 10.0);
}

TEST(SparseHinfNorm, AgreesWithTheDenseNormAndIsCertified) {
  for (unsigned seed : {6u, 7u, 8u}) {
    const SparseLowRankSystem sys = RandomSystem(50, 30, 30, 2, 0.1, seed);
    const HinfNormResult exact = HinfNorm(sys.ToDense());
    ASSERT_TRUE(exact.stable);
    const SparseHinfNormResult r = SparseHinfNorm(sys);
    EXPECT_NEAR(r.sampled_norm, exact.norm, kNormRel * exact.norm) << "seed " << seed;
    EXPECT_LE(r.sampled_norm, exact.norm * (1.0 + 1e-9)) << "seed " << seed;  // a lower bound
    EXPECT_TRUE(r.certified);
    EXPECT_TRUE(r.stability_checked && r.stable);
    EXPECT_FALSE(r.sampling_missed_peak);
    EXPECT_LE(r.norm, r.upper_bound);
    EXPECT_GE(r.upper_bound, exact.norm);
    EXPECT_LE(r.upper_bound, exact.norm * (1.0 + 1e-9));
  }
}

TEST(SparseHinfNorm, WithoutCertificateIsAnUncertifiedLowerBound) {
  const SparseLowRankSystem sys = RandomSystem(50, 30, 30, 2, 0.1, 9u);
  const HinfNormResult exact = HinfNorm(sys.ToDense());
  SparseHinfNormOptions o;
  o.certify_max_states = 0;
  const SparseHinfNormResult r = SparseHinfNorm(sys, o);
  EXPECT_FALSE(r.certified);
  EXPECT_FALSE(r.stability_checked);
  EXPECT_TRUE(std::isinf(r.upper_bound));
  EXPECT_EQ(r.norm, r.sampled_norm);
  EXPECT_NEAR(r.norm, exact.norm, kNormRel * exact.norm);
  // The value is attained: re-evaluating at the reported frequency gives it back.
  SparseFrequencyResponse fr(sys);
  EXPECT_NEAR(fr.MaxSingularValue(r.peak_frequency), r.norm, kSigmaRel * r.norm);
}

// Four well damped pairs -0.5 +- j b (b = 20, 40, 80, 100, residue 1: peaks of about 1 whose
// tails lift the grid values near them) and one lightly damped pair -1e-4 +- 60j of residue
// 0.01 (a peak of 0.01 / 2e-4 = 50 and of width about 1e-4, but only about 0.01 / 15 a grid
// step away), beside a random stable part, no update (r = 0). The grid's best local maxima,
// which step 2 refines, are the wide peaks: the grid alone misses the narrow one. With the
// pair in `resonances` the sampled norm is the dense exact norm (kNormRel), also from a pair
// that the caller got slightly wrong (1e-6 off, and the conjugate).
TEST(SparseHinfNorm, ResonancesOfTheCallerCatchAPeakNarrowerThanTheGrid) {
  const SparseLowRankSystem base = RandomSystem(30, 2, 2, 0, 0.1, 11u);
  const double a[] = {0.5, 0.5, 1e-4, 0.5, 0.5}, b[] = {20.0, 40.0, 60.0, 80.0, 100.0},
               r[] = {1.0, 1.0, 0.01, 1.0, 1.0};
  const int n = 40;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, 2),
                  C = Eigen::MatrixXd::Zero(2, n);
  A.topLeftCorner(30, 30) = Eigen::MatrixXd(base.A);
  B.topRows(30) = Eigen::MatrixXd(base.B);
  C.leftCols(30) = Eigen::MatrixXd(base.C);
  for (int k = 0; k < 5; ++k) {
    const int i = 30 + 2 * k;
    A.block(i, i, 2, 2) << -a[k], b[k], -b[k], -a[k];
    B(i, 0) = std::sqrt(r[k]);
    C(1, i + 1) = std::sqrt(r[k]);
  }
  SparseLowRankSystem sys;
  sys.A = A.sparseView(0.0, 0.0);
  sys.B = B.sparseView(0.0, 0.0);
  sys.C = C.sparseView(0.0, 0.0);
  sys.D = base.D;
  sys.L = Eigen::MatrixXd::Zero(n, 0);
  sys.P = Eigen::MatrixXd::Zero(0, n);
  sys.R = Eigen::MatrixXd::Zero(2, 0);
  sys.Q = Eigen::MatrixXd::Zero(0, 2);
  const HinfNormResult exact = HinfNorm(sys.ToDense());
  ASSERT_TRUE(exact.stable);
  ASSERT_NEAR(exact.peak_frequency, 60.0, 0.01);
  SparseHinfNormOptions o;
  o.certify_max_states = 0;
  const SparseHinfNormResult grid = SparseHinfNorm(sys, o);
  EXPECT_LT(grid.norm, 0.5 * exact.norm);  // the grid missed it
  for (const std::complex<double> pair :
       {std::complex<double>(-1e-4, 60.0), std::complex<double>(-1e-4, -60.0 * (1 + 1e-6))}) {
    o.resonances = {pair};
    const SparseHinfNormResult s = SparseHinfNorm(sys, o);
    EXPECT_NEAR(s.norm, exact.norm, kNormRel * exact.norm) << pair;
    EXPECT_LE(s.norm, exact.norm * (1.0 + 1e-9)) << pair;  // still a lower bound
    EXPECT_NEAR(s.peak_frequency, exact.peak_frequency, 1e-6 * 60.0) << pair;
    ASSERT_FALSE(s.local_peaks.empty());
    EXPECT_EQ(s.local_peaks.front().value, s.norm) << pair;
  }
  // A well damped eigenvalue (wider than the grid's spacing) adds no sample.
  o.resonances = {std::complex<double>(-20.0, 40.0)};
  EXPECT_EQ(SparseHinfNorm(sys, o).evaluations, grid.evaluations);
}

TEST(SparseHinfNorm, UnstableClosedLoopIsInfiniteWhenCertified) {
  SparseLowRankSystem sys = RandomSystem(30, 20, 20, 2, 0.1, 10u);
  sys.A = sys.A + 0.5 * Eigen::MatrixXd::Identity(30, 30).sparseView(0.0, 0.0);  // abscissa +0.3
  const SparseHinfNormResult r = SparseHinfNorm(sys);
  EXPECT_TRUE(r.stability_checked);
  EXPECT_FALSE(r.stable);
  EXPECT_TRUE(std::isinf(r.norm));
}

}  // namespace
}  // namespace ftc::lti
