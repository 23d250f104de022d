// The exact H-infinity norm must never report less than the true value. Stress cases: the
// regression of a missed peak (a closed loop with gains near 4e3), ill-scaled realisations
// (state similarity transforms with condition numbers 1e4 to 1e10), closed loops with large
// feedback gains, poles within 1e-6 of the axis, peaks at very low and very high frequency,
// each in both eigenvalue paths (square-reduced and dense). The reference is independent of the
// Hamiltonian: a dense log-spaced sweep of sigma_max of the same realisation, refined by
// golden-section search around its ten best points (and, for the regression, SLICOT AB13DD's
// value). Ill-scaled realisations are made by diagonal similarity transforms with power-of-two
// entries (exact in floating point, so the transfer function is unchanged and the sweep of the
// well-scaled realisation is the reference); a dense ill-conditioned T would change the
// transfer function itself by about eps cond(T)^2, beyond what a double-precision sweep can
// referee (that needs SLICOT reference values, not made yet). A norm below the reference by more than kNeverBelow (relative) fails; the norm must
// also be attained: sigma_max at the returned frequency equals it to kAttained.
#include "synth/lti/hinf_norm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <cmath>
#include <random>
#include <vector>

#include "synth/lti/frequency_response.h"

namespace ftc::lti {
namespace {

constexpr double kNeverBelow = 1e-9;  // relative: norm >= (1 - kNeverBelow) * reference
constexpr double kAttained = 1e-9;    // relative: |sigma_max(G(j w_peak)) - norm| / norm

// sup_w sigma_max(G(jw)) by a dense sweep over [lo, hi] (log spaced, n points, plus 0) and
// golden-section refinement around the ten best sweep points.
double SweepReference(const StateSpace& sys, double lo, double hi, int n = 40000) {
  const FrequencyResponse fr(sys);
  std::vector<std::pair<double, double>> pts;
  pts.reserve(static_cast<std::size_t>(n) + 1);
  pts.emplace_back(fr.MaxSingularValue(0.0), 0.0);
  for (int i = 0; i < n; ++i) {
    const double w = lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1));
    pts.emplace_back(fr.MaxSingularValue(w), w);
  }
  double best = 0.0;
  for (const auto& p : pts) best = std::max(best, p.first);
  std::vector<std::pair<double, double>> top = pts;
  std::partial_sort(top.begin(), top.begin() + 10, top.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  const double step = std::pow(hi / lo, 1.0 / (n - 1));
  for (int k = 0; k < 10; ++k) {
    double a = std::max(0.0, top[static_cast<std::size_t>(k)].second / step);
    double b = top[static_cast<std::size_t>(k)].second * step;
    for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
      const double m1 = a + 0.381966 * (b - a), m2 = a + 0.618034 * (b - a);
      if (fr.MaxSingularValue(m1) > fr.MaxSingularValue(m2)) b = m2; else a = m1;
    }
    best = std::max(best, fr.MaxSingularValue(0.5 * (a + b)));
  }
  return best;
}

StateSpace Transform(const StateSpace& s, const Eigen::MatrixXd& T) {
  const Eigen::MatrixXd Ti = T.inverse();
  return StateSpace::Make(T * s.A * Ti, T * s.B, s.C * Ti, s.D);
}

// A diagonal similarity transform with power-of-two entries spread over [1, cond], in a random
// order: exact in floating point.
Eigen::MatrixXd IllScaling(int n, double cond, std::mt19937& rng) {
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = k;
  std::shuffle(order.begin(), order.end(), rng);
  const double top = std::round(std::log2(cond));
  Eigen::VectorXd d(n);
  for (int k = 0; k < n; ++k) {
    d[order[static_cast<std::size_t>(k)]] = std::ldexp(1.0, static_cast<int>(std::round(top * k / (n - 1))));
  }
  return d.asDiagonal();
}

// Stable random system with modes spread over [w_lo, w_hi] rad/s and dampings in [z_lo, z_hi].
StateSpace RandomModal(int pairs, int nu, int ny, double w_lo, double w_hi, double z_lo,
                       double z_hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = 2 * pairs;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B(n, nu), C(ny, n), D(ny, nu);
  for (int k = 0; k < pairs; ++k) {
    const double w = w_lo * std::pow(w_hi / w_lo, u(rng));
    const double z = z_lo * std::pow(z_hi / z_lo, u(rng));
    A(2 * k, 2 * k) = -z * w;
    A(2 * k, 2 * k + 1) = w * std::sqrt(1 - z * z);
    A(2 * k + 1, 2 * k) = -w * std::sqrt(1 - z * z);
    A(2 * k + 1, 2 * k + 1) = -z * w;
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < nu; ++j) B(i, j) = g(rng);
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < n; ++j) C(i, j) = g(rng);
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < nu; ++j) D(i, j) = 0.1 * g(rng);
  return StateSpace::Make(A, B, C, D);
}

void ExpectNeverBelow(const StateSpace& sys, double reference, const std::string& what) {
  for (bool square : {true, false}) {
    HinfNormOptions o;
    o.square_reduced = square;
    const HinfNormResult r = HinfNorm(sys, o);
    ASSERT_TRUE(r.stable) << what;
    EXPECT_GE(r.norm, (1.0 - kNeverBelow) * reference)
        << what << (square ? " (square-reduced)" : " (dense)") << ": norm " << r.norm
        << " at " << r.peak_frequency << ", reference " << reference;
    if (std::isfinite(r.peak_frequency)) {
      const double at = FrequencyResponse(sys).MaxSingularValue(r.peak_frequency);
      EXPECT_NEAR(at, r.norm, kAttained * r.norm) << what << ": not attained at the peak";
    }
  }
}

TEST(HinfStress, MissedPeakRegression) {
  // A static output-feedback closed loop on a COMPleib plant (gains near 4e3, |A| near 1e4):
  // the highest peak 2.6895064958661736 at 0.62075 rad/s (SLICOT AB13DD), a lower local one
  // 2.68183 at 0.9803 rad/s where the norm used to stop.
  Eigen::MatrixXd A(6, 6), B(6, 1), C(3, 6), D(3, 1);
  A << 0, 0, 0, 1, 0, 0,  //
      0, 0, 0, 0, 1, 0,   //
      0, 0, 0, 0, 0, 1,   //
      -6844.678212564104, 7579.537272479856, -734.8590599157524, 644.0478504019454,
      -711.9369226658596, 67.88907226391416,  //
      3678.2667862893077, -4073.39564501367, 395.12885872436254, 2555.906898174642,
      -2831.646312344728, 275.7394141700861,  //
      633.2822852549591, -701.2283254932374, 67.34604023827833, -639.9909497153175,
      708.7166470021175, -68.73569728680003;
  B << 0, 0, 0.010000000000000002, 0.6788907226391423, 2.7573941417008605, -0.08735697286800093;
  C << 0, 0, 1, 0, 0, 0,  //
      3921.637935104823, -4342.611462064989, 420.9735269601656, -1175.1198081165833,
      1300.7450864655452, -125.62527834896196,  //
      -755.2265088300276, 836.469834598802, -81.24332576877441, -2024.834940460004,
      2242.8381485450423, -218.0032080850383;
  D << 0, -1.2562527834896198, -2.1800320808503812;
  const StateSpace sys = StateSpace::Make(A, B, C, D);
  const double slicot = 2.6895064958661736;
  ExpectNeverBelow(sys, slicot, "regression (SLICOT)");
  ExpectNeverBelow(sys, SweepReference(sys, 1e-3, 1e5), "regression (sweep)");
  const HinfNormResult r = HinfNorm(sys);
  EXPECT_NEAR(r.peak_frequency, 0.62075, 1e-4);
  EXPECT_NEAR(r.norm, slicot, 1e-8 * slicot);  // AB13DD's own tolerance is about 1e-8
}

TEST(HinfStress, IllScaledRealisations) {
  std::mt19937 rng(2026);
  for (double cond : {1e4, 1e6, 1e8, 1e10}) {
    for (int trial = 0; trial < 6; ++trial) {
      const StateSpace base = RandomModal(3 + trial % 3, 2, 2, 0.1, 100.0, 0.01, 0.5, rng);
      const double reference = SweepReference(base, 1e-3, 1e4);
      const StateSpace sys = Transform(base, IllScaling(base.nx(), cond, rng));
      ExpectNeverBelow(sys, reference,
                       "cond " + std::to_string(cond) + " trial " + std::to_string(trial));
    }
  }
}

TEST(HinfStress, ClosedLoopsWithLargeFeedbackGains) {
  // A collocated plant (y = B^T x, A + A^T negative definite) under u = -K y + w with
  // K = scale (M M^T + I): stable for every scale, and stiff for large ones (closed-loop poles
  // from about 0.1 to scale |B|^2 rad/s), as a tuned static output feedback with gains near
  // 1e2 .. 1e4 is. Measured: w -> [y; z] with z a random output.
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (double scale : {1e2, 1e3, 1e4}) {
    for (int trial = 0; trial < 6; ++trial) {
      const StateSpace p = RandomModal(3 + trial % 2, 2, 1, 0.3, 3.0, 0.05, 0.5, rng);
      Eigen::MatrixXd M(2, 2);
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) M(i, j) = g(rng);
      const Eigen::MatrixXd K = scale * (M * M.transpose() + Eigen::MatrixXd::Identity(2, 2));
      const Eigen::MatrixXd Acl = p.A - p.B * K * p.B.transpose();
      Eigen::MatrixXd C(3, p.nx());
      C.topRows(2) = p.B.transpose();
      C.bottomRows(1) = p.C;
      const StateSpace cl = StateSpace::Make(Acl, p.B, C, Eigen::MatrixXd::Zero(3, 2));
      const double reference = SweepReference(cl, 1e-4, 1e7);
      ExpectNeverBelow(cl, reference, "scale " + std::to_string(scale) + " trial " +
                                          std::to_string(trial));
    }
  }
}

TEST(HinfStress, PolesNearTheAxisAndPeaksAtExtremeFrequencies) {
  std::mt19937 rng(11);
  struct Band {
    double w_lo, w_hi, z_lo, z_hi;
  };
  // Damping down to 1e-6 (poles within about 1e-6 w of the axis), peaks at 1e-4 and 1e5 rad/s.
  const Band bands[] = {{0.5, 5.0, 1e-6, 1e-5}, {1e-4, 3e-4, 1e-3, 1e-2}, {1e5, 3e5, 1e-3, 1e-2},
                        {1e-4, 1e5, 1e-4, 1e-1}};
  for (const Band& b : bands) {
    for (int trial = 0; trial < 5; ++trial) {
      const StateSpace sys = RandomModal(2 + trial % 3, 1, 2, b.w_lo, b.w_hi, b.z_lo, b.z_hi, rng);
      // The sweep needs points within the resonance (width about z w): use the modes themselves.
      const FrequencyResponse fr(sys);
      double reference = SweepReference(sys, b.w_lo / 30.0, b.w_hi * 30.0);
      const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(sys.A).eigenvalues();
      for (Eigen::Index k = 0; k < poles.size(); ++k) {
        const double wp = std::abs(poles[k].imag());
        for (double f = 1.0 - 3e-5; f <= 1.0 + 3e-5; f += 1e-7) {
          reference = std::max(reference, fr.MaxSingularValue(wp * f));
        }
      }
      ExpectNeverBelow(sys, reference, "band " + std::to_string(b.w_lo) + ".." +
                                           std::to_string(b.w_hi) + " trial " + std::to_string(trial));
    }
  }
}

// A pole within rounding of the axis: a closed loop the tuner met mid-search (an x-pitch goal
// plant with motor lag and a second-order Pade hold of 0.5 ms, so ||A|| near 5e7 after the
// hold's c0 = 12 / tau^2). Its slowest mode -1.38e-7 +- 1.8343j passes the stability test
// (Re < -1000 eps max|lambda| = -2.2e-8), but jw I - A is numerically singular at the mode
// (an LU pivot below n eps (||H||_1 + w)), so sigma_max cannot be evaluated there: the norm is
// unbounded to working precision and must come back as +infinity at that frequency, not as
// an error and never as a finite value. (It used to throw and end `ftcsynth --config` with an
// internal error.)
TEST(HinfStress, PoleWithinRoundingOfTheAxisGivesInfinity) {
  Eigen::MatrixXd A(11, 11), B(11, 1), C(1, 11), D(1, 1);
  A << -80.0, 0, 0, -1509.321573737823, -1597.254017680292, -5746.507593946367, -1409.699215276653, 3767.517522971445, 0, 0, 0,  //
      0, 0, 1.0, 0, 0, 0, 0, 0, 0, 0, 0,  //
      1.0, -48000000.0, -12000.0, 0, 0, 0, 0, 0, 0, 0, 0,  //
      0, 0, 0, 0, 1.0, 0, 0, 0, 0, 0, 0,  //
      0, 0, 0, 0, 0, 9.81, 0, 0, 0, 0, 0,  //
      0, 0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0,  //
      0.19999999999999996, 0, -4799.999999999999, 0, 0, 0, 0, 0, 0, 0, 0,  //
      0, 0, 0, -1.0, 0, 0, 0, 0, 0, 0, 0,  //
      0, 0, 0, 125000.0, 0, 0, 0, 0, -100.0, 0, 0,  //
      0, 0, 0, 250000.0, 0, 0, 0, 0, -180.0, -100.0, 0,  //
      0, 0, 0, 500000.0, 0, 0, 0, 0, -360.0, -180.0, -100000.0;
  B << 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0;
  C << 0, 0, 0, 1000000.0, 0, 0, 0, 0, -720.0, -360.0, -199980.0;
  D << 0;
  const StateSpace sys = StateSpace::Make(A, B, C, D);
  const double w0 = 1.834272050397773;
  const FrequencyResponse fr(sys);
  bool singular = false;
  try {
    (void)fr.MaxSingularValue(w0);
  } catch (const std::invalid_argument&) {
    singular = true;
  }
  ASSERT_TRUE(singular) << "the case no longer reaches the singular path";
  for (bool square_reduced : {true, false}) {
    HinfNormOptions o;
    o.square_reduced = square_reduced;
    const HinfNormResult r = HinfNorm(sys, o);
    EXPECT_TRUE(r.stable);
    EXPECT_TRUE(std::isinf(r.norm)) << r.norm;
    EXPECT_GT(r.peak_frequency, 0.0);
    EXPECT_TRUE(std::isfinite(r.peak_frequency));
  }
}

}  // namespace
}  // namespace ftc::lti
