#include "synth/lti/margins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace ftc::lti {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One named tolerance per precision.
constexpr double kExact = 1e-12;         // closed-form / analytic references (relative)
constexpr double kOctave = 1e-10;        // Octave control package (SLICOT) printed to 16 digits
constexpr double kPaper = 1e-4;          // 4-decimal values printed in a paper
constexpr double kDegExact = 1e-9;       // phase margins in degrees against closed forms
constexpr double kPeakFrequency = 1e-5;  // argmax of a smooth peak: ~sqrt(norm tolerance)

// Controllable canonical realisation of num(s) / den(s) (den monic, deg num <= deg den),
// coefficients highest power first, as tf() takes them.
StateSpace Tf(std::vector<double> num, std::vector<double> den) {
  const double lead = den[0];
  for (double& c : den) c /= lead;
  for (double& c : num) c /= lead;
  const int n = static_cast<int>(den.size()) - 1;
  while (static_cast<int>(num.size()) < n + 1) num.insert(num.begin(), 0.0);
  const double d = num[0];
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, 1), C(1, n),
                  D(1, 1);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) {
    A(n - 1, j) = -den[n - j];
    C(0, j) = num[n - j] - d * den[n - j];  // strictly proper part after removing d
  }
  if (n > 0) B(n - 1, 0) = 1.0;
  D(0, 0) = d;
  return StateSpace::Make(A, B, C, D);
}

Complex Eval(const StateSpace& L, double w) {
  const int n = L.nx();
  const Eigen::MatrixXcd M = Complex(0, w) * Eigen::MatrixXcd::Identity(n, n) - L.A.cast<Complex>();
  return (L.C.cast<Complex>() * M.partialPivLu().solve(L.B.cast<Complex>()))(0, 0) + L.D(0, 0);
}

// ---- classical margins -----------------------------------------------------------------

TEST(Margins, ThirdOrderWithIntegratorAnalytic) {
  // L = 1/(s (s+1) (s+2)). Phase crossover: the denominator at s = jw is
  // -3 w^2 + j (2 w - w^3), real at w^2 = 2, where L = -1/6: GM = 6 at w = sqrt(2).
  // Gain crossover: |L|^2 = 1 <=> x (x + 1) (x + 4) = 1 with x = w^2, i.e.
  // x^3 + 5 x^2 + 4 x - 1 = 0, solved below by the trigonometric form of Cardano's formula;
  // PM = 180 - 90 - atan(w) - atan(w / 2) degrees.
  const StateSpace L = Tf({1.0}, {1.0, 3.0, 2.0, 0.0});
  const LoopMargins m = ComputeMargins(L);
  EXPECT_NEAR(m.gain_margin, 6.0, 6.0 * kExact);
  EXPECT_NEAR(m.gain_margin_frequency, std::sqrt(2.0), kExact);

  // Depressed cubic: x = y - 5/3, y^3 + p y + q = 0.
  const double a = 5.0, b = 4.0, c = -1.0;
  const double p = b - a * a / 3.0;
  const double q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
  std::vector<double> roots;
  for (int k = 0; k < 3; ++k) {
    const double y =
        2.0 * std::sqrt(-p / 3.0) *
        std::cos(std::acos(1.5 * q / p * std::sqrt(-3.0 / p)) / 3.0 - 2.0 * kPi * k / 3.0);
    roots.push_back(y - a / 3.0);
  }
  double x = -1.0;
  for (double r : roots) {
    if (r > 0.0) x = r;  // exactly one positive root (Descartes: one sign change)
  }
  ASSERT_GT(x, 0.0);
  const double wc = std::sqrt(x);
  const double pm = 90.0 - (std::atan(wc) + std::atan(wc / 2.0)) * 180.0 / kPi;
  EXPECT_NEAR(m.phase_margin_frequency, wc, kExact);
  EXPECT_NEAR(m.phase_margin_deg, pm, kDegExact);
  EXPECT_TRUE(m.closed_loop_stable);

  // Octave 9 control 4.x: pkg load control; [gm,pm,wg,wp]=margin(tf(1,[1 3 2 0]))
  //   gm = 5.999999999999999, pm = 53.41078617769918, wg = 1.414213562373095,
  //   wp = 0.445747959631895
  EXPECT_NEAR(m.gain_margin, 5.999999999999999, 6.0 * kOctave);
  EXPECT_NEAR(m.phase_margin_deg, 53.41078617769918, 53.4 * kOctave);
  EXPECT_NEAR(m.gain_margin_frequency, 1.414213562373095, kOctave);
  EXPECT_NEAR(m.phase_margin_frequency, 0.445747959631895, kOctave);
}

TEST(Margins, SeilerExampleAgainstOctave) {
  // Octave: [gm,pm,wg,wp]=margin(tf(25,[1 10 10 10]))
  //   gm = 3.600000000000001, pm = 29.11036913041571, wg = 3.162277660168380,
  //   wp = 1.784435620829972
  // (analytic: the denominator at jw is 10 - 10 w^2 + j w (10 - w^2), real at w^2 = 10,
  //  L = 25 / (10 - 100) = -1/3.6.)
  const LoopMargins m = ComputeMargins(Tf({25.0}, {1.0, 10.0, 10.0, 10.0}));
  EXPECT_NEAR(m.gain_margin, 3.6, 3.6 * kExact);
  EXPECT_NEAR(m.gain_margin_frequency, std::sqrt(10.0), kExact);
  EXPECT_NEAR(m.phase_margin_deg, 29.11036913041571, 29.1 * kOctave);
  EXPECT_NEAR(m.phase_margin_frequency, 1.784435620829972, kOctave);
  EXPECT_TRUE(m.closed_loop_stable);
}

TEST(Margins, FirstOrderHasNoPhaseCrossover) {
  // L = 4/(s+1): the phase stays in (-90, 0], so GM = inf (frequency NaN).
  // |L| = 1 at w = sqrt(15); PM = 180 - atan(sqrt(15)) degrees.
  // Octave: [gm,pm,wg,wp]=margin(tf(4,[1 1])) -> gm = Inf, pm = 104.4775121859299,
  //   wg = NaN, wp = 3.872983346207417
  const LoopMargins m = ComputeMargins(Tf({4.0}, {1.0, 1.0}));
  EXPECT_EQ(m.gain_margin, kInf);
  EXPECT_TRUE(std::isnan(m.gain_margin_frequency));
  EXPECT_NEAR(m.phase_margin_frequency, std::sqrt(15.0), kExact);
  EXPECT_NEAR(m.phase_margin_deg, 180.0 - std::atan(std::sqrt(15.0)) * 180.0 / kPi, kDegExact);
  EXPECT_NEAR(m.phase_margin_deg, 104.4775121859299, 104.5 * kOctave);
  EXPECT_TRUE(m.closed_loop_stable);

  // A gain below 1 everywhere: no gain crossover either.
  const LoopMargins small = ComputeMargins(Tf({0.5}, {1.0, 1.0}));
  EXPECT_EQ(small.phase_margin_deg, kInf);
  EXPECT_TRUE(std::isnan(small.phase_margin_frequency));
  EXPECT_EQ(small.gain_margin, kInf);
}

TEST(Margins, UnstableClosedLoop) {
  // L = 20/(s (s+1) (s+2)): phase crossover as above (w = sqrt(2), L = -20/6), GM = 0.3 < 1.
  // Octave: [gm,pm,wg,wp]=margin(tf(20,[1 3 2 0])) -> gm = 0.300000000000000,
  //   pm = 331.9185903098726 (unwrapped; ours is wrapped to (-180, 180]: 331.918... - 360),
  //   wg = 1.414213562373095, wp = 2.425255512440557
  const LoopMargins m = ComputeMargins(Tf({20.0}, {1.0, 3.0, 2.0, 0.0}));
  EXPECT_NEAR(m.gain_margin, 0.3, 0.3 * kExact);
  EXPECT_NEAR(m.gain_margin_frequency, std::sqrt(2.0), kExact);
  EXPECT_NEAR(m.phase_margin_deg, 331.9185903098726 - 360.0, 28.1 * kOctave);
  EXPECT_NEAR(m.phase_margin_frequency, 2.425255512440557, kOctave);
  EXPECT_FALSE(m.closed_loop_stable);
}

TEST(Margins, LightlyDampedModeAgainstOctave) {
  // L = 2/((s+1)(s^2 + 0.02 s + 1)); closed loop s^3 + 1.02 s^2 + 1.02 s + 3 is unstable
  // (Routh: 1.02 * 1.02 < 3).
  // Octave: [gm,pm,wg,wp]=margin(tf(2,conv([1 1],[1 0.02 1])))
  //   gm = 2.020000000000000e-02, pm = 305.8976297020145 (unwrapped), wg = 1.009950493836208,
  //   wp = 1.459478046112525
  // Analytic phase crossover: Im of the denominator w (1.02 - w^2) = 0 -> w^2 = 1.02, where
  // the denominator is 1 - 1.02 w^2 = -0.0404, L = -2/0.0404: GM = 0.0202.
  const LoopMargins m = ComputeMargins(Tf({2.0}, {1.0, 1.02, 1.02, 1.0}));
  EXPECT_NEAR(m.gain_margin, 0.0202, 0.0202 * kExact);
  EXPECT_NEAR(m.gain_margin_frequency, std::sqrt(1.02), kExact);
  EXPECT_NEAR(m.phase_margin_deg, 305.8976297020145 - 360.0, 54.1 * kOctave);
  EXPECT_NEAR(m.phase_margin_frequency, 1.459478046112525, kOctave);
  EXPECT_FALSE(m.closed_loop_stable);
}

TEST(Margins, DoubleIntegratorAgainstOctave) {
  // L = 0.5 (s + 0.5) / (s^2 (s + 5)): two poles at 0, phase -180 + atan(w/0.5) - atan(w/5)
  // never reaches -180 for w > 0 (it starts there at w = 0+, where |L| is infinite).
  // Octave: [gm,pm,wg,wp]=margin(tf(0.5*[1 0.5],[1 5 0 0]))
  //   gm = Inf, pm = 22.47513952882127, wg = NaN, wp = 0.234909456191085
  const LoopMargins m = ComputeMargins(Tf({0.5, 0.25}, {1.0, 5.0, 0.0, 0.0}));
  EXPECT_EQ(m.gain_margin, kInf);
  EXPECT_NEAR(m.phase_margin_deg, 22.47513952882127, 22.5 * kOctave);
  EXPECT_NEAR(m.phase_margin_frequency, 0.234909456191085, kOctave);
  EXPECT_TRUE(m.closed_loop_stable);
}

TEST(Margins, MarginallyStableLoopHasUnitGainMargin) {
  // L = (s + 2)/(s (s^2 + 0.4 s + 4)): 1 + L = 0 <=> s^3 + 0.4 s^2 + 5 s + 2 = 0, which has
  // roots +-j sqrt(5): the loop sits on the stability boundary, L(j sqrt(5)) = -1 exactly
  // ((2 + j sqrt5) / (j sqrt5 (-1 + 0.4 j sqrt5)) = (2 + j sqrt5) / (-2 - j sqrt5)), so
  // sqrt(5) is both a phase crossover with GM = 1 and a gain crossover with PM = 0.
  // Octave: [gm,pm,wg,wp]=margin(tf([1 2],[1 0.4 4 0]))
  //   gm = 1.000000000000001, pm = 102.2250526951287, wg = 2.236067977499790,
  //   wp = 0.563111663600587
  // Octave's pm misses the crossover at sqrt(5) (where |L| = 1 and the phase is -180); it
  // reports the one at 0.5631, which we also find.
  const StateSpace L = Tf({1.0, 2.0}, {1.0, 0.4, 4.0, 0.0});
  const LoopMargins m = ComputeMargins(L);
  EXPECT_NEAR(m.gain_margin, 1.0, kExact);
  EXPECT_NEAR(m.gain_margin_frequency, std::sqrt(5.0), kExact);
  EXPECT_NEAR(m.phase_margin_deg, 0.0, kDegExact);
  EXPECT_NEAR(m.phase_margin_frequency, std::sqrt(5.0), kExact);
  const LoopCrossings c = ComputeAllCrossings(L);
  // |L| crosses 1 three times: at 0.5631 (Octave's), near 1.588 and at sqrt(5); each is
  // checked against an independent evaluation of |L(jw)|.
  ASSERT_EQ(c.gain_crossover_frequencies.size(), 3u);
  EXPECT_NEAR(c.gain_crossover_frequencies[0], 0.563111663600587, kOctave);
  EXPECT_NEAR(c.phase_margins_deg[0], 102.2250526951287, 102.2 * kOctave);
  EXPECT_NEAR(c.gain_crossover_frequencies[2], std::sqrt(5.0), kExact);
  for (double w : c.gain_crossover_frequencies) {
    EXPECT_NEAR(std::abs(Eval(L, w)), 1.0, kExact) << "w = " << w;
  }
}

TEST(Margins, FeedthroughAgainstOctave) {
  // L = (2 s^2 + s + 1)/(s^2 + 3 s + 2), D = 2, |L(j inf)| = 2.
  // Octave: [gm,pm,wg,wp]=margin(tf([2 1 1],[1 3 2])) -> gm = Inf, pm = 240, wg = NaN,
  //   wp = 1.732050807568878.  Ours is wrapped to (-180, 180]: 240 - 360 = -120.
  // Analytic: at w = sqrt(3), L = (-5 + j sqrt(3)) / (-1 + 3 j sqrt(3)) = (1 + j sqrt(3)) / 2,
  // |L| = 1 and arg L = 60 deg.
  const StateSpace L = Tf({2.0, 1.0, 1.0}, {1.0, 3.0, 2.0});
  ASSERT_EQ(L.D(0, 0), 2.0);
  const LoopMargins m = ComputeMargins(L);
  EXPECT_EQ(m.gain_margin, kInf);
  EXPECT_NEAR(m.phase_margin_frequency, std::sqrt(3.0), kExact);
  EXPECT_NEAR(m.phase_margin_deg, -120.0, kDegExact);
  EXPECT_TRUE(m.closed_loop_stable);
}

TEST(Margins, NegativeFeedthroughCrossesAtInfinity) {
  // L = -0.5 + 1/(s+1) = (-0.5 s + 0.5)/(s+1): real only at w = 0 (L = 0.5 > 0) and at
  // w = inf (L = -0.5). Closed loop with gain k: pole at -(1 + k/2)/(1 - k/2), which leaves
  // the left half-plane through infinity at k = 2 = 1/|D|: GM = 2 at w = inf.
  // (Octave's margin ignores w = inf and returns gm = Inf here.)
  const LoopMargins m = ComputeMargins(Tf({-0.5, 0.5}, {1.0, 1.0}));
  EXPECT_NEAR(m.gain_margin, 2.0, kExact);
  EXPECT_EQ(m.gain_margin_frequency, kInf);
  EXPECT_TRUE(m.closed_loop_stable);
}

TEST(Margins, NegativeDcGainCrossesAtZero) {
  // L = -0.25/(s+1) with positive feedback built in: L(0) = -0.25 is on the negative real
  // axis, so GM = 4 at w = 0; the closed loop pole -1 + 0.25 is stable.
  const LoopMargins m = ComputeMargins(Tf({-0.25}, {1.0, 1.0}));
  EXPECT_NEAR(m.gain_margin, 4.0, 4.0 * kExact);
  EXPECT_EQ(m.gain_margin_frequency, 0.0);
  EXPECT_TRUE(m.closed_loop_stable);
}

TEST(Margins, CrossingsAreRootsOfTheScalarEquations) {
  // Every reported crossing satisfies its equation to near rounding, on a loop with several
  // crossings: L = 2/((s+1)(s^2 + 0.02 s + 1)) times a lead (s + 0.5)/(s + 5) and 10.
  const StateSpace L = Tf({20.0, 10.0}, {1.0, 6.02, 6.12, 6.1, 5.0});
  const LoopCrossings c = ComputeAllCrossings(L);
  ASSERT_FALSE(c.gain_crossover_frequencies.empty());
  for (double w : c.gain_crossover_frequencies) {
    EXPECT_NEAR(std::abs(Eval(L, w)), 1.0, kExact) << "w = " << w;
  }
  for (std::size_t i = 0; i < c.phase_crossover_frequencies.size(); ++i) {
    const Complex l = Eval(L, c.phase_crossover_frequencies[i]);
    EXPECT_LT(l.real(), 0.0);
    EXPECT_NEAR(l.imag() / std::abs(l), 0.0, kExact);
    EXPECT_NEAR(c.gain_margins[i], 1.0 / std::abs(l), kExact * c.gain_margins[i]);
  }
}

TEST(Margins, CrossingsMatchADenseGridScan) {
  // Independent check on random loops (fixed seed, uniform entries from the raw 32-bit
  // mt19937 stream so the systems are the same on every platform): every sign change of
  // |L| - 1, and of Im L where Re L < 0, on a fine logarithmic grid over [1e-3, 1e3] must
  // bracket a reported crossing, and every reported crossing in that range must be found by
  // the scan (no spurious roots).
  std::mt19937 rng(20240611u);
  auto uniform = [&]() { return -1.0 + 2.0 * (rng() / 4294967296.0); };
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 5;
    Eigen::MatrixXd A(n, n), B(n, 1), C(1, n), D(1, 1);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) A(i, j) = 3.0 * uniform();
      B(i, 0) = uniform();
      C(0, i) = 4.0 * uniform();
    }
    D(0, 0) = trial % 3 == 0 ? 0.3 * uniform() : 0.0;
    const StateSpace L = StateSpace::Make(A, B, C, D);
    const LoopCrossings c = ComputeAllCrossings(L);
    const int kGridPoints = 200000;
    std::vector<double> gain_brackets, phase_brackets;  // left ends of bracketing intervals
    double w_prev = 1e-3;
    Complex l_prev = Eval(L, w_prev);
    for (int k = 1; k <= kGridPoints; ++k) {
      const double w = 1e-3 * std::pow(1e6, static_cast<double>(k) / kGridPoints);
      const Complex l = Eval(L, w);
      if ((std::abs(l) > 1.0) != (std::abs(l_prev) > 1.0)) gain_brackets.push_back(w_prev);
      if ((l.imag() > 0.0) != (l_prev.imag() > 0.0) && l.real() < 0.0 && l_prev.real() < 0.0 &&
          std::abs(l) < 1e6) {
        phase_brackets.push_back(w_prev);
      }
      w_prev = w;
      l_prev = l;
    }
    const double ratio = std::pow(1e6, 1.0 / kGridPoints);
    auto count_in = [&](const std::vector<double>& found, double lo, double hi) {
      int count = 0;
      for (double w : found) count += (w >= lo * (1.0 - 1e-12) && w <= hi * (1.0 + 1e-12));
      return count;
    };
    for (double lo : gain_brackets) {
      EXPECT_GE(count_in(c.gain_crossover_frequencies, lo, lo * ratio), 1)
          << "trial " << trial << ": gain crossover missed near w = " << lo;
    }
    for (double lo : phase_brackets) {
      EXPECT_GE(count_in(c.phase_crossover_frequencies, lo, lo * ratio), 1)
          << "trial " << trial << ": phase crossover missed near w = " << lo;
    }
    auto in_scan = [](double w) { return w > 1e-3 && w < 1e3; };
    int found_gain = 0, found_phase = 0;
    for (double w : c.gain_crossover_frequencies) found_gain += in_scan(w);
    for (double w : c.phase_crossover_frequencies) found_phase += in_scan(w);
    EXPECT_EQ(found_gain, static_cast<int>(gain_brackets.size())) << "trial " << trial;
    EXPECT_EQ(found_phase, static_cast<int>(phase_brackets.size())) << "trial " << trial;
  }
}

TEST(Margins, RejectsNonSiso) {
  const StateSpace mimo = StateSpace::Gain(Eigen::MatrixXd::Identity(2, 2));
  EXPECT_THROW(ComputeMargins(mimo), std::invalid_argument);
  EXPECT_THROW(ComputeDiskMargin(mimo), std::invalid_argument);
}

// ---- disk margins ----------------------------------------------------------------------

TEST(DiskMargin, SeilerPackardGahinetExample) {
  // Seiler, Packard, Gahinet 2020 (and docs/goals.md, Margins): L = 25/(s^3 + 10 s^2 + 10 s + 10)
  // has balanced disk gain margins [0.6273, 1.5942].
  const DiskMargin dm = ComputeDiskMargin(Tf({25.0}, {1.0, 10.0, 10.0, 10.0}));
  EXPECT_NEAR(dm.gain_low, 0.6273, kPaper);
  EXPECT_NEAR(dm.gain_high, 1.5942, kPaper);
  // Octave (SLICOT AB13DD H-infinity norm of S - 1/2, tolerance 1e-12; the default
  // tolerance 0.01 stops at the lower value 2.182961441498957):
  //   L=tf(25,[1 10 10 10]); S=feedback(1,L); [n,f]=norm(ss(S)-0.5,inf,1e-12)
  //   -> n = 2.182965003316431, f = 1.955027059289129;
  //   a = 1/n = 0.458092547741612, gmin = (2-a)/(2+a) = 0.627278030550569,
  //   gmax = (2+a)/(2-a) = 1.594189420474824, dpm = 2 atan(a/2) = 25.80170937845269 deg.
  EXPECT_NEAR(dm.alpha, 0.458092547741612, kOctave);
  EXPECT_NEAR(dm.gain_low, 0.627278030550569, kOctave);
  EXPECT_NEAR(dm.gain_high, 1.594189420474824, kOctave);
  EXPECT_NEAR(dm.phase_margin_deg, 25.80170937845269, 25.8 * kOctave);
  // The peak frequency of a smooth maximum is determined only to ~sqrt(tolerance).
  EXPECT_NEAR(dm.frequency, 1.955027059289129, kPeakFrequency);
  // Balanced disk: gain_high = 1 / gain_low.
  EXPECT_NEAR(dm.gain_high * dm.gain_low, 1.0, kExact);
}

TEST(DiskMargin, SkewedAgainstOctaveNorm) {
  // L = 1/(s (s+1) (s+2)), sigma = 0.4: alpha = 1 / || S + (0.4 - 1)/2 ||_inf.
  // Octave: L=tf(1,[1 3 2 0]); S=feedback(1,L); [n2,f2]=norm(ss(S)-0.5*(1-0.4),inf,1e-12)
  //   -> n2 = 1.315684836342749, f2 = 0.686792419202052
  const double sigma = 0.4;
  const DiskMargin dm = ComputeDiskMargin(Tf({1.0}, {1.0, 3.0, 2.0, 0.0}), sigma);
  EXPECT_NEAR(dm.alpha, 1.0 / 1.315684836342749, kOctave);
  const double a = dm.alpha;
  EXPECT_NEAR(dm.gain_low, (2.0 - (1.0 - sigma) * a) / (2.0 + (1.0 + sigma) * a), kExact);
  EXPECT_NEAR(dm.gain_high, (2.0 + (1.0 - sigma) * a) / (2.0 - (1.0 + sigma) * a), kExact);
  EXPECT_NEAR(dm.frequency, 0.686792419202052, kPeakFrequency);
  // Balanced: Octave [n1,f1]=norm(ss(S)-0.5,inf,1e-12) -> n1 = 1.174374259811455,
  // f1 = 0.643594252904751.
  const DiskMargin balanced = ComputeDiskMargin(Tf({1.0}, {1.0, 3.0, 2.0, 0.0}));
  EXPECT_NEAR(balanced.alpha, 1.0 / 1.174374259811455, kOctave);
  EXPECT_NEAR(balanced.frequency, 0.643594252904751, kPeakFrequency);
  // The disk margin is never larger than the classical margins it bounds.
  const LoopMargins m = ComputeMargins(Tf({1.0}, {1.0, 3.0, 2.0, 0.0}));
  EXPECT_LT(balanced.gain_high, m.gain_margin);
  EXPECT_LT(balanced.phase_margin_deg, m.phase_margin_deg);
}

TEST(DiskMargin, IntegratorLoopAnalytic) {
  // L = k/s: S - 1/2 = (s - k) / (2 (s + k)) is all-pass with gain 1/2, so alpha = 2:
  // gain_high = inf, gain_low = 0, DPM = 2 atan(1) = 90 deg.
  const DiskMargin dm = ComputeDiskMargin(Tf({3.0}, {1.0, 0.0}));
  EXPECT_NEAR(dm.alpha, 2.0, 2.0 * 1e-9);
  EXPECT_NEAR(dm.phase_margin_deg, 90.0, 1e-7);
  EXPECT_NEAR(dm.gain_low, 0.0, 1e-9);
  EXPECT_GT(dm.gain_high, 1e8);  // (2 + alpha)/(2 - alpha) with alpha within 1e-9 of 2
}

TEST(DiskMargin, UnstableClosedLoopHasZeroDisk) {
  const DiskMargin dm = ComputeDiskMargin(Tf({20.0}, {1.0, 3.0, 2.0, 0.0}));
  EXPECT_EQ(dm.alpha, 0.0);
  EXPECT_EQ(dm.gain_low, 1.0);
  EXPECT_EQ(dm.gain_high, 1.0);
  EXPECT_EQ(dm.phase_margin_deg, 0.0);
}

TEST(DiskMargin, ConversionsMatchTheDiskGeometry) {
  // The disk is the image of |delta| <= alpha under f = (2 + (1-s) delta)/(2 - (1+s) delta).
  // Its inverse delta(f) = 2 (f - 1) / ((1 - s) + (1 + s) f) must have |delta| = alpha at the
  // reported gain margins and at e^{j DPM}; and the boundary's real extremes are the gains.
  for (double sigma : {-0.6, -0.2, 0.0, 0.3, 0.8}) {
    for (double alpha : {0.05, 0.4, 0.9, 1.3}) {
      if ((1.0 + sigma) * alpha >= 2.0) continue;
      const DiskMargin d = DiskFromAlpha(alpha, sigma);
      auto delta = [&](Complex f) { return 2.0 * (f - 1.0) / ((1.0 - sigma) + (1.0 + sigma) * f); };
      // gain_low is clamped at 0 when the disk reaches the negative real axis.
      const double g1 = (2.0 - (1.0 - sigma) * alpha) / (2.0 + (1.0 + sigma) * alpha);
      EXPECT_EQ(d.gain_low, std::max(0.0, g1));
      EXPECT_NEAR(std::abs(delta(g1)), alpha, kExact) << sigma << " " << alpha;
      EXPECT_NEAR(std::abs(delta(d.gain_high)), alpha, kExact) << sigma << " " << alpha;
      const double phi = d.phase_margin_deg * kPi / 180.0;
      EXPECT_NEAR(std::abs(delta(std::polar(1.0, phi))), alpha, kExact) << sigma << " " << alpha;
      double re_min = kInf, re_max = -kInf;
      for (int k = 0; k < 3600; ++k) {
        const Complex dl = std::polar(alpha, 2.0 * kPi * k / 3600.0);
        const Complex f = (2.0 + (1.0 - sigma) * dl) / (2.0 - (1.0 + sigma) * dl);
        re_min = std::min(re_min, f.real());
        re_max = std::max(re_max, f.real());
      }
      // k = 0 and k = 1800 are exactly delta = +alpha and -alpha.
      EXPECT_NEAR(re_min, g1, kExact * (1.0 + d.gain_high));
      EXPECT_NEAR(re_max, d.gain_high, kExact * (1.0 + d.gain_high));
    }
  }
  // Balanced closed forms (Seiler et al. 2020): gmax = (2 + a)/(2 - a), DPM = 2 atan(a/2).
  const DiskMargin b = DiskFromAlpha(0.7);
  EXPECT_NEAR(b.gain_high, 2.7 / 1.3, kExact);
  EXPECT_NEAR(b.gain_low, 1.3 / 2.7, kExact);
  EXPECT_NEAR(b.phase_margin_deg, 2.0 * std::atan(0.35) * 180.0 / kPi, kDegExact);
}

TEST(DiskMargin, AlphaForTargets) {
  // docs/goals.md, Margins: 12 dB and 45 deg give alpha = max(1.2, 0.828) = 1.2 (rounded);
  // exactly 2 (GM - 1)/(GM + 1) with GM = 10^(12/20) = 3.98107...
  const double gm = std::pow(10.0, 12.0 / 20.0);
  EXPECT_NEAR(DiskAlphaForTargets(12.0, 45.0), 2.0 * (gm - 1.0) / (gm + 1.0), kExact);
  EXPECT_NEAR(DiskAlphaForTargets(12.0, 45.0), 1.2, 5e-3);
  // PM-driven: 6 dB (alpha 0.6647) and 60 deg (2 tan 30 deg = 1.1547).
  EXPECT_NEAR(DiskAlphaForTargets(6.0, 60.0), 2.0 * std::tan(kPi / 6.0), kExact);
  // Round trip: the balanced disk of that alpha has exactly the binding margin.
  const DiskMargin d = DiskFromAlpha(DiskAlphaForTargets(6.0, 60.0));
  EXPECT_NEAR(d.phase_margin_deg, 60.0, kDegExact);
  EXPECT_THROW(DiskAlphaForTargets(-1.0, 30.0), std::invalid_argument);
  EXPECT_THROW(DiskAlphaForTargets(6.0, 180.0), std::invalid_argument);
}

}  // namespace
}  // namespace ftc::lti
