#include "synth/lti/hinf_norm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "synth/lti/frequency_response.h"
#include "tests/testing/random_matrix.h"

namespace ftc::lti {
namespace {

// One tolerance per precision.
constexpr double kNormRel = 1e-10;      // the norm vs an analytic value (= default tolerance)
constexpr double kRoundoffRel = 1e-13;  // two evaluations of the same quantity, relative
constexpr double kFreqRel = 1e-6;       // a peak frequency vs an analytic value, relative
constexpr double kInf = std::numeric_limits<double>::infinity();

StateSpace Siso(Eigen::MatrixXd A, Eigen::VectorXd b, Eigen::RowVectorXd c, double d) {
  return StateSpace::Make(std::move(A), b, c, Eigen::MatrixXd::Constant(1, 1, d));
}

// 1 / (s^2 + 2 zeta w0 s + w0^2) in controllable companion form.
StateSpace SecondOrder(double zeta, double w0) {
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -w0 * w0, -2 * zeta * w0;
  return Siso(A, Eigen::Vector2d(0, 1), Eigen::RowVector2d(1, 0), 0.0);
}

// Random stable system: A = random - (spectral abscissa + margin) I.
StateSpace RandomStable(int n, int nu, int ny, unsigned seed, bool with_d) {
  std::mt19937 rng(seed);
  auto rand = [&](int r, int c) { return testing::RandomNormal(rng, r, c); };
  Eigen::MatrixXd A = rand(n, n);
  const double abscissa = A.eigenvalues().real().maxCoeff();
  A -= (abscissa + 0.1) * Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd D = with_d ? rand(ny, nu) : Eigen::MatrixXd::Zero(ny, nu);
  return StateSpace::Make(A, rand(n, nu), rand(ny, n), D);
}

TEST(HinfNorm, FirstOrderPeakAtDc) {
  // k / (s + a): |G(jw)| = k / sqrt(w^2 + a^2), maximal k / a at w = 0 (analytic).
  const double k = 3.0, a = 0.5;
  const HinfNormResult r =
      HinfNorm(Siso(Eigen::MatrixXd::Constant(1, 1, -a), Eigen::VectorXd::Constant(1, k),
                    Eigen::RowVectorXd::Ones(1), 0.0));
  EXPECT_TRUE(r.stable);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.norm, k / a, kNormRel * k / a);
  EXPECT_EQ(r.peak_frequency, 0.0);
}

TEST(HinfNorm, LightlyDampedSecondOrder) {
  // |G(jw)|^2 = 1 / ((w0^2 - w^2)^2 + (2 zeta w0 w)^2) peaks at w = w0 sqrt(1 - 2 zeta^2) with
  // value 1 / (2 zeta sqrt(1 - zeta^2) w0^2) (analytic, differentiate the denominator).
  for (double zeta : {1e-4, 1e-2, 0.3}) {
    for (double w0 : {0.01, 1.0, 250.0}) {
      const double peak = 1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta) * w0 * w0);
      const double wpk = w0 * std::sqrt(1 - 2 * zeta * zeta);
      const HinfNormResult r = HinfNorm(SecondOrder(zeta, w0));
      EXPECT_TRUE(r.stable);
      EXPECT_NEAR(r.norm, peak, kNormRel * peak) << "zeta " << zeta << " w0 " << w0;
      EXPECT_NEAR(r.peak_frequency, wpk, kFreqRel * wpk) << "zeta " << zeta << " w0 " << w0;
    }
  }
}

TEST(HinfNorm, PoleVeryNearTheAxis) {
  // zeta = 1e-7: the peak 1 / (2 zeta sqrt(1 - zeta^2)) = 5e6 (analytic, w0 = 1).
  const double zeta = 1e-7;
  const double peak = 1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta));
  for (const bool square_reduced : {true, false}) {
    const HinfNormResult r = HinfNorm(SecondOrder(zeta, 1.0), {.square_reduced = square_reduced});
    EXPECT_TRUE(r.stable);
    // sigma_max itself is evaluated with condition ~ 1 / zeta = 1e7 at the resonance, so the
    // agreement is limited to ~1e7 eps ~ 1e-9 by the evaluation, not by the iteration.
    EXPECT_NEAR(r.norm, peak, 1e-8 * peak) << "square_reduced " << square_reduced;
  }
}

TEST(HinfNorm, StaticGainIsSigmaMaxOfD) {
  // D = [3 0; 4 0] has singular values 5, 0 (analytic).
  Eigen::MatrixXd D(2, 2);
  D << 3, 0, 4, 0;
  const HinfNormResult r = HinfNorm(StateSpace::Gain(D));
  EXPECT_TRUE(r.stable);
  EXPECT_NEAR(r.norm, 5.0, kRoundoffRel * 5.0);
  EXPECT_EQ(r.peak_frequency, 0.0);
  EXPECT_EQ(r.iterations, 0);
}

TEST(HinfNorm, SupremumAtInfinityFromD) {
  // G(s) = (s + 0.5) / (s + 1) = 1 - 0.5 / (s + 1): |G(jw)|^2 = (w^2 + 0.25) / (w^2 + 1) < 1,
  // rising to 1 as w -> inf (analytic). The sup is not attained: peak_frequency = +inf.
  const HinfNormResult r =
      HinfNorm(Siso(Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::VectorXd::Constant(1, 1.0),
                    Eigen::RowVectorXd::Constant(1, -0.5), 1.0));
  EXPECT_TRUE(r.stable);
  EXPECT_NEAR(r.norm, 1.0, kNormRel);
  EXPECT_EQ(r.peak_frequency, kInf);
}

TEST(HinfNorm, NonzeroDWithFinitePeak) {
  // G(s) = 2 + 1/(s^2 + 0.2 s + 1) (zeta = 0.1, w0 = 1). Reference: sigma_max on a fine grid
  // around the resonance, then the peak must not be below it and must be attained.
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -1, -0.2;
  const StateSpace sys = Siso(A, Eigen::Vector2d(0, 1), Eigen::RowVector2d(1, 0), 2.0);
  const HinfNormResult r = HinfNorm(sys);
  const FrequencyResponse fr(sys);
  double grid_max = 0.0;
  for (double w = 0.9; w <= 1.1; w += 1e-5) grid_max = std::max(grid_max, fr.MaxSingularValue(w));
  EXPECT_GE(r.norm, grid_max * (1 - kRoundoffRel));
  EXPECT_LE(r.norm, grid_max * (1 + 1e-9));  // grid step 1e-5, curvature ~ 100: ~1e-9 gap
  EXPECT_NEAR(fr.MaxSingularValue(r.peak_frequency), r.norm, kRoundoffRel * r.norm);
}

TEST(HinfNorm, UnstableGivesInfinity) {
  const HinfNormResult r =
      HinfNorm(Siso(Eigen::MatrixXd::Constant(1, 1, 0.3), Eigen::VectorXd::Ones(1),
                    Eigen::RowVectorXd::Ones(1), 0.0));
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.norm, kInf);
  EXPECT_TRUE(std::isnan(r.peak_frequency));
}

TEST(HinfNorm, MarginalPoleGivesInfinity) {
  // Undamped oscillator (poles +-2j) and an integrator in series with a stable pole.
  EXPECT_EQ(HinfNorm(SecondOrder(0.0, 2.0)).norm, kInf);
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, 0, -1;
  const HinfNormResult r = HinfNorm(Siso(A, Eigen::Vector2d(0, 1), Eigen::RowVector2d(1, 0), 0));
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.norm, kInf);
}

TEST(HinfNorm, MimoDiagonal) {
  // diag(2 / (s + 1), 1 / (s^2 + 0.02 s + 1)): the norm is the larger channel's peak,
  // max(2, 1 / (2 * 0.01 * sqrt(1 - 1e-4))) = 50.0025... at w = sqrt(1 - 2e-4) (analytic).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
  A(0, 0) = -1;
  A(1, 2) = 1;
  A(2, 1) = -1;
  A(2, 2) = -0.02;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3, 2);
  B(0, 0) = 2;
  B(2, 1) = 1;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2, 3);
  C(0, 0) = 1;
  C(1, 1) = 1;
  const HinfNormResult r = HinfNorm(StateSpace::Make(A, B, C, Eigen::MatrixXd::Zero(2, 2)));
  const double zeta = 0.01;
  const double peak = 1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(r.norm, peak, kNormRel * peak);
  EXPECT_NEAR(r.peak_frequency, std::sqrt(1 - 2 * zeta * zeta), kFreqRel);
}

TEST(HinfNorm, XPitchClosedLoop) {
  // The paper's x-pitch loop (eq. 9 with integral), closed with K = [30 17.7 56.3 9.9],
  // K_I = 24.5; from x_r to x. Reference: a dense grid (the DC gain is 1: integral action).
  Eigen::MatrixXd A(5, 5);
  A << 0, 1, 0, 0, 0,    //
      0, 0, 9.81, 0, 0,  //
      0, 0, 0, 1, 0,     //
      0, 0, 0, 0, 0,     //
      -1, 0, 0, 0, 0;
  Eigen::VectorXd bu = Eigen::VectorXd::Zero(5);
  bu(3) = 1;
  Eigen::RowVectorXd k(5);
  k << 30.0, 17.7, 56.3, 9.9, -24.5;
  Eigen::VectorXd br = Eigen::VectorXd::Zero(5);
  br(4) = 1;
  Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(5);
  c(0) = 1;
  const StateSpace sys = Siso(A - bu * k, br, c, 0.0);
  const HinfNormResult r = HinfNorm(sys);
  ASSERT_TRUE(r.stable);
  const FrequencyResponse fr(sys);
  EXPECT_NEAR(fr.MaxSingularValue(0.0), 1.0, kRoundoffRel);
  double grid_max = 0.0;
  for (const double w : LogSpace(1e-3, 1e3, 20001))
    grid_max = std::max(grid_max, fr.MaxSingularValue(w));
  EXPECT_GE(r.norm, grid_max * (1 - kRoundoffRel));
  EXPECT_NEAR(fr.MaxSingularValue(r.peak_frequency), r.norm, kRoundoffRel * r.norm);
}

TEST(HinfNorm, RandomSystemsBoundTheGridAndAttainThePeak) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const int n = 2 + static_cast<int>(seed % 6) * 4;  // 2 .. 22
    const int nu = 1 + static_cast<int>(seed % 3);
    const int ny = 1 + static_cast<int>((seed / 3) % 3);
    const StateSpace sys = RandomStable(n, nu, ny, seed, seed % 2 == 0);
    const HinfNormResult r = HinfNorm(sys);
    ASSERT_TRUE(r.stable);
    ASSERT_TRUE(r.converged);
    const FrequencyResponse fr(sys);
    double grid_max = 0.0;
    for (const double w : LogSpace(1e-3, 1e3, 4001))
      grid_max = std::max(grid_max, fr.MaxSingularValue(w));
    // norm >= sigma_max on a dense grid (the grid can only under-estimate).
    EXPECT_GE(r.norm, grid_max * (1 - kRoundoffRel)) << "seed " << seed;
    // The norm is attained at the returned frequency.
    const double at_peak =
        std::isinf(r.peak_frequency)
            ? MaxSingularValue(Eigen::MatrixXcd(sys.D.cast<std::complex<double>>()))
            : fr.MaxSingularValue(r.peak_frequency);
    EXPECT_NEAR(at_peak, r.norm, kNormRel * r.norm) << "seed " << seed;
    // The unstructured 2n x 2n eigenvalue path gives the same norm.
    const HinfNormResult rd = HinfNorm(sys, {.square_reduced = false});
    EXPECT_NEAR(rd.norm, r.norm, kNormRel * r.norm) << "seed " << seed;
  }
}

TEST(HinfNorm, StiffSystemWithSlowResonance) {
  // x1'' + 2 zeta w0 x1' + w0^2 x1 = u, then the lag x3 = p / (s + p) x1, y = x3, with w0 = 0.01,
  // zeta = 0.05, p = 1e3. |H| / w0 ~ 2e5, so squaring the Hamiltonian would find w0 only to
  // ~eps 4e10 ~ 1e-5: the automatic switch to the dense path must keep the norm exact.
  // Reference (analytic): the second-order peak 1 / (2 zeta sqrt(1 - zeta^2) w0^2) at
  // w_pk = w0 sqrt(1 - 2 zeta^2) times the lag gain p / sqrt(w_pk^2 + p^2) there; the lag shifts
  // the peak frequency by O(1e-10), which changes the value only at second order (~1e-20).
  // (With p = 1e5 and zeta = 1e-3 the evaluation of G itself is ill-conditioned: the orthogonal
  // Hessenberg reduction mixes the fast row into the resonant block, and sigma_max comes out
  // ~1e-7 relative high; AB13DD's Hessenberg-based evaluation has the same structure.)
  const double w0 = 0.01, zeta = 0.05, p = 1e3;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
  A(0, 1) = 1;
  A(1, 0) = -w0 * w0;
  A(1, 1) = -2 * zeta * w0;
  A(2, 0) = p;  // x3' = -p x3 + p x1
  A(2, 2) = -p;
  const StateSpace sys = Siso(A, Eigen::Vector3d(0, 1, 0), Eigen::RowVector3d(0, 0, 1), 0.0);
  const double wpk = w0 * std::sqrt(1 - 2 * zeta * zeta);
  const double peak =
      1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta) * w0 * w0) * p / std::sqrt(wpk * wpk + p * p);
  for (const bool square_reduced : {true, false}) {
    const HinfNormResult r = HinfNorm(sys, {.square_reduced = square_reduced});
    EXPECT_NEAR(r.norm, peak, kNormRel * peak) << "square_reduced " << square_reduced;
    EXPECT_NEAR(r.peak_frequency, wpk, kFreqRel * wpk);
  }
}

TEST(HinfNorm, IterationCapReportsNotConverged) {
  // With one Hamiltonian allowed the result is still an attained lower bound, and converged
  // says whether the uncapped run needed more than one.
  const StateSpace sys = RandomStable(12, 2, 2, 11, false);
  const HinfNormResult full = HinfNorm(sys);
  const HinfNormResult capped = HinfNorm(sys, {.relative_tolerance = 1e-10, .max_iterations = 1});
  EXPECT_LE(capped.norm, full.norm * (1 + kRoundoffRel));
  EXPECT_EQ(capped.iterations, 1);
  EXPECT_EQ(capped.converged, full.iterations <= 1);
  const FrequencyResponse fr(sys);
  EXPECT_NEAR(fr.MaxSingularValue(capped.peak_frequency), capped.norm, kRoundoffRel * capped.norm);
}

// A modal system: `pairs` 2 x 2 blocks with poles -zeta w +- j w sqrt(1 - zeta^2) (w log-uniform
// in [1e-2, 1e2], zeta log-uniform in [1e-3, 1]) and `reals` real poles in [-1e2, -1e-2], then a
// random orthogonal similarity so that A is full; B and C random.
StateSpace ManyModes(int pairs, int reals, int nu, int ny, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0), z(-3.0, 0.0);
  const int n = 2 * pairs + reals;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < pairs; ++k) {
    const double w = std::pow(10.0, u(rng)), zeta = std::pow(10.0, z(rng)) * (1 - 1e-9);
    const double re = -zeta * w, im = w * std::sqrt(1 - zeta * zeta);
    A.block(2 * k, 2 * k, 2, 2) << re, im, -im, re;
  }
  for (int k = 2 * pairs; k < n; ++k) A(k, k) = -std::pow(10.0, u(rng));
  const Eigen::MatrixXd Q = testing::RandomNormal(rng, n, n).householderQr().householderQ();
  return StateSpace::Make(Q * A * Q.transpose(), testing::RandomNormal(rng, n, nu),
                          testing::RandomNormal(rng, ny, n), Eigen::MatrixXd::Zero(ny, nu));
}

TEST(HinfNorm, FewerTestFrequenciesGiveTheSameNorm) {
  // The test frequencies only seed the lower bound (HinfNormOptions::max_test_frequencies):
  // with any cap, none included, the iteration ends at the same norm to the tolerance. 40 to
  // 70 poles in the upper half-plane, damping ratios down to 1e-3 (peaks about 1e-3 w wide).
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const int pairs = 20 + static_cast<int>(seed % 4) * 10, reals = 20;
    const StateSpace sys = ManyModes(pairs, reals, 1 + static_cast<int>(seed % 3), 2, seed);
    const HinfNormResult all = HinfNorm(sys, {.max_test_frequencies = 1000});
    ASSERT_TRUE(all.converged) << "seed " << seed;
    const FrequencyResponse fr(sys);
    for (const int cap : {0, 4, 16}) {
      const HinfNormResult r = HinfNorm(sys, {.max_test_frequencies = cap});
      ASSERT_TRUE(r.converged) << "seed " << seed << " cap " << cap;
      // Both are within (1 + 2 tol) of the supremum, so within 2 tol of each other.
      EXPECT_NEAR(r.norm, all.norm, 2 * kNormRel * all.norm) << "seed " << seed << " cap " << cap;
      EXPECT_NEAR(fr.MaxSingularValue(r.peak_frequency), r.norm, kRoundoffRel * r.norm)
          << "seed " << seed << " cap " << cap;
      // A poorer seed costs iterations, never the result: with quadratic convergence a few
      // (at most 2 more here: 3 against 1 with no test frequency; cap 16 needs 1 in every case).
      EXPECT_LE(r.iterations, all.iterations + 3) << "seed " << seed << " cap " << cap;
    }
  }
  // The default cap (64) keeps every test frequency of a system with fewer poles: bit-identical.
  const StateSpace small = ManyModes(20, 10, 2, 2, 99);
  const HinfNormResult d = HinfNorm(small), u = HinfNorm(small, {.max_test_frequencies = 1000});
  EXPECT_EQ(d.norm, u.norm);
  EXPECT_EQ(d.evaluations, u.evaluations);
}

TEST(HinfNorm, InvariantUnderSimilarityAndScaling) {
  const StateSpace sys = RandomStable(8, 2, 3, 42, true);
  const HinfNormResult r = HinfNorm(sys);
  // State similarity x = T z with a random well-conditioned T: same transfer function.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(8, 8);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) T(i, j) += 0.3 * u(rng);
  const Eigen::MatrixXd Ti = T.inverse();
  const HinfNormResult rs =
      HinfNorm(StateSpace::Make(Ti * sys.A * T, Ti * sys.B, sys.C * T, sys.D));
  EXPECT_NEAR(rs.norm, r.norm, kNormRel * r.norm);
  // Output scaling by alpha scales the norm by |alpha|.
  const double alpha = -7.5;
  const HinfNormResult ra = HinfNorm(StateSpace::Make(sys.A, sys.B, alpha * sys.C, alpha * sys.D));
  EXPECT_NEAR(ra.norm, std::abs(alpha) * r.norm, kNormRel * std::abs(alpha) * r.norm);
  // Time scaling A -> c A, B -> c B: G_c(s) = G(s / c), same norm, peak frequency times c.
  const double cs = 40.0;
  const HinfNormResult rt = HinfNorm(StateSpace::Make(cs * sys.A, cs * sys.B, sys.C, sys.D));
  EXPECT_NEAR(rt.norm, r.norm, kNormRel * r.norm);
  if (std::isfinite(r.peak_frequency) && r.peak_frequency > 0) {
    EXPECT_NEAR(rt.peak_frequency, cs * r.peak_frequency, kFreqRel * cs * r.peak_frequency);
  }
}

TEST(HinfNorm, ZeroSystemAndZeroB) {
  const StateSpace z =
      StateSpace::Make(-Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Zero(3, 1),
                       Eigen::MatrixXd::Ones(1, 3), Eigen::MatrixXd::Zero(1, 1));
  EXPECT_EQ(HinfNorm(z).norm, 0.0);
  const StateSpace d =
      StateSpace::Make(-Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Zero(3, 1),
                       Eigen::MatrixXd::Ones(1, 3), Eigen::MatrixXd::Constant(1, 1, -2.0));
  EXPECT_NEAR(HinfNorm(d).norm, 2.0, kRoundoffRel * 2.0);
}

TEST(HinfNorm, RejectsBadOptions) {
  const StateSpace sys = SecondOrder(0.5, 1.0);
  EXPECT_THROW(HinfNorm(sys, {.relative_tolerance = -1.0}), std::invalid_argument);
  EXPECT_THROW(HinfNorm(sys, {.relative_tolerance = 1e-10, .max_iterations = 0}),
               std::invalid_argument);
  EXPECT_THROW(HinfNorm(sys, {.max_test_frequencies = -1}), std::invalid_argument);
}

// Band-limited norms (HinfNormOptions::frequency_low/high, systune's Focus). Reference:
// |G(jw)| of 1/(s^2 + 2 zeta s + 1) in closed form, 1/sqrt((1 - w^2)^2 + (2 zeta w)^2), which
// increases up to the resonance sqrt(1 - 2 zeta^2) and decreases after it.
double SecondOrderGain(double zeta, double w) {
  return 1.0 / std::sqrt((1 - w * w) * (1 - w * w) + 4 * zeta * zeta * w * w);
}

TEST(HinfNorm, BandBelowTheResonanceEndsAtItsHighEdge) {
  HinfNormOptions o;
  o.frequency_low = 0.0;
  o.frequency_high = 0.5;
  const HinfNormResult r = HinfNorm(SecondOrder(0.05, 1.0), o);
  EXPECT_NEAR(r.norm, SecondOrderGain(0.05, 0.5), kNormRel * r.norm);
  EXPECT_DOUBLE_EQ(r.peak_frequency, 0.5);
}

TEST(HinfNorm, BandAboveTheResonanceStartsAtItsLowEdge) {
  HinfNormOptions o;
  o.frequency_low = 2.0;
  const HinfNormResult r = HinfNorm(SecondOrder(0.05, 1.0), o);
  EXPECT_NEAR(r.norm, SecondOrderGain(0.05, 2.0), kNormRel * r.norm);
  EXPECT_DOUBLE_EQ(r.peak_frequency, 2.0);
}

TEST(HinfNorm, BandContainingTheResonanceGivesTheFullNorm) {
  HinfNormOptions o;
  o.frequency_low = 0.5;
  o.frequency_high = 3.0;
  const StateSpace g = SecondOrder(0.01, 1.0);
  const HinfNormResult r = HinfNorm(g, o);
  const HinfNormResult full = HinfNorm(g);
  EXPECT_NEAR(r.norm, full.norm, kNormRel * full.norm);
  EXPECT_NEAR(r.peak_frequency, std::sqrt(1 - 2 * 0.01 * 0.01), kFreqRel);
}

TEST(HinfNorm, BandExcludingADTermSupremum) {
  // (s + 10)/(s + 1): |G(0)| = 10, |G(inf)| = 1, decreasing in w.
  // G = 1 + 9/(s + 1). On [3, 30] the sup is at w = 3: sqrt(100 + 9)/sqrt(1 + 9).
  HinfNormOptions o;
  o.frequency_low = 3.0;
  o.frequency_high = 30.0;
  const StateSpace g =
      Siso((Eigen::MatrixXd(1, 1) << -1).finished(), (Eigen::VectorXd(1) << 9).finished(),
           (Eigen::RowVectorXd(1) << 1).finished(), 1.0);
  const HinfNormResult r = HinfNorm(g, o);
  EXPECT_NEAR(r.norm, std::sqrt(109.0 / 10.0), kNormRel * r.norm);
  EXPECT_DOUBLE_EQ(r.peak_frequency, 3.0);
  // Reversed: 1 - 0.9/(s + 1) rises from 0.1 to 1 at infinity; on [0, 2] the sup is at 2,
  // below sigma(D) = 1, which is then no bound.
  const StateSpace h =
      Siso((Eigen::MatrixXd(1, 1) << -1).finished(), (Eigen::VectorXd(1) << -0.9).finished(),
           (Eigen::RowVectorXd(1) << 1).finished(), 1.0);
  HinfNormOptions o2;
  o2.frequency_high = 2.0;
  const HinfNormResult r2 = HinfNorm(h, o2);
  // |(s + 0.1)/(s + 1)| at w = 2: sqrt(4.01 / 5).
  EXPECT_NEAR(r2.norm, std::sqrt(4.01 / 5.0), kNormRel * r2.norm);
  EXPECT_DOUBLE_EQ(r2.peak_frequency, 2.0);
}

TEST(HinfNorm, RandomSystemsOnABandBoundTheGrid) {
  for (unsigned seed = 1; seed <= 15; ++seed) {
    const StateSpace g = RandomStable(4 + static_cast<int>(seed % 7), 2, 2, 100 + seed, seed % 2);
    HinfNormOptions o;
    o.frequency_low = 0.3;
    o.frequency_high = 4.0;
    const HinfNormResult r = HinfNorm(g, o);
    const FrequencyResponse fr(g);
    double grid = 0.0;
    for (double w : LogSpace(0.3, 4.0, 4001)) grid = std::max(grid, fr.MaxSingularValue(w));
    EXPECT_GE(r.norm * (1 + kRoundoffRel), grid) << seed;
    EXPECT_GE(r.peak_frequency, 0.3);
    EXPECT_LE(r.peak_frequency, 4.0);
    EXPECT_NEAR(fr.MaxSingularValue(r.peak_frequency), r.norm, kRoundoffRel * 10 * r.norm) << seed;
  }
}

TEST(HinfNorm, RejectsABadBand) {
  HinfNormOptions o;
  o.frequency_low = 2.0;
  o.frequency_high = 1.0;
  EXPECT_THROW(HinfNorm(SecondOrder(0.1, 1.0), o), std::invalid_argument);
  o.frequency_low = -1.0;
  o.frequency_high = 1.0;
  EXPECT_THROW(HinfNorm(SecondOrder(0.1, 1.0), o), std::invalid_argument);
}

}  // namespace
}  // namespace ftc::lti
