#include "synth/lti/step_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace ftc::lti {
namespace {

constexpr double kPi = std::numbers::pi;

// One named tolerance per precision.
constexpr double kExact = 1e-12;    // exact propagation / closed forms, relative
constexpr double kExpm = 1e-13;     // matrix exponential entries against cos/sin/exp
constexpr double kGrid = 1e-9;      // crossings and peak values off the automatic grid (Hermite
                                    // interpolation; measured errors up to 7e-11)
constexpr double kPeakTime = 1e-7;  // argmax of a smooth peak: ~sqrt of the value error
                                    // (measured up to 2.1e-8, zeta = 0.1)

StateSpace Ss(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D) {
  return StateSpace::Make(std::move(A), std::move(B), std::move(C), std::move(D));
}

Eigen::MatrixXd M1(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

// wn^2 / (s^2 + 2 zeta wn s + wn^2) in controllable form.
StateSpace SecondOrder(double wn, double zeta) {
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0.0, 1.0, -wn * wn, -2.0 * zeta * wn;
  B << 0.0, 1.0;
  C << wn * wn, 0.0;
  return Ss(A, B, C, M1(0.0));
}

// Root of f on [a, b] (f(a), f(b) of opposite signs) by bisection to the last bit.
double Bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200 && b - a > 0.0; ++i) {
    const double m = 0.5 * (a + b);
    if (m == a || m == b) break;
    const double fm = f(m);
    if ((fm > 0.0) == (fa > 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// ---- matrix exponential ------------------------------------------------------------------

TEST(MatrixExponential, RotationNilpotentAndInverse) {
  // e^{[0 w; -w 0]} = [cos w, sin w; -sin w, cos w]; w = 0.01 uses a low-degree Pade
  // approximant, w = 30 the [13/13] one with scaling and squaring.
  for (double w : {0.01, 0.5, 2.0, 30.0}) {
    Eigen::MatrixXd M(2, 2);
    M << 0.0, w, -w, 0.0;
    const Eigen::MatrixXd E = MatrixExponential(M);
    EXPECT_NEAR(E(0, 0), std::cos(w), kExpm * (1.0 + w)) << w;
    EXPECT_NEAR(E(0, 1), std::sin(w), kExpm * (1.0 + w)) << w;
    EXPECT_NEAR(E(1, 0), -std::sin(w), kExpm * (1.0 + w)) << w;
    EXPECT_NEAR(E(1, 1), std::cos(w), kExpm * (1.0 + w)) << w;
  }
  Eigen::MatrixXd N(3, 3);
  N << 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0;  // e^N = I + N + N^2 / 2
  Eigen::MatrixXd expected(3, 3);
  expected << 1.0, 1.0, 0.5, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0;
  EXPECT_LT((MatrixExponential(N) - expected).norm(), kExpm);
  Eigen::MatrixXd R(3, 3);
  R << -1.0, 2.0, 0.5, 0.3, -4.0, 1.0, 0.0, 0.7, -0.2;
  R *= 3.0;
  const Eigen::MatrixXd prod = MatrixExponential(R) * MatrixExponential(-R);
  EXPECT_LT((prod - Eigen::MatrixXd::Identity(3, 3)).norm(), 1e-10);  // cond(e^R) ~ 1e5
  // Diagonal: e^{diag(d)} = diag(e^d).
  const Eigen::Vector3d d(-20.0, 0.1, 3.0);
  const Eigen::MatrixXd Ed = MatrixExponential(d.asDiagonal().toDenseMatrix());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(Ed(i, i), std::exp(d(i)), kExpm * std::exp(d(i)));
  EXPECT_THROW(MatrixExponential(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
}

// ---- Step --------------------------------------------------------------------------------

TEST(Step, ExactZohMatchesAnalyticFirstOrder) {
  // 1/(s + a): y(t) = (1 - e^{-a t}) / a, exactly at every sample however coarse the grid.
  const double a = 3.0;
  const StateSpace sys = Ss(M1(-a), M1(1.0), M1(1.0), M1(0.0));
  const StepResponse r = Step(sys, 5.0, 11);
  ASSERT_EQ(r.t.size(), 11u);
  ASSERT_EQ(r.y.size(), 11u);
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    EXPECT_NEAR(r.t[k], 0.5 * k, kExact);
    const double exact = (1.0 - std::exp(-a * r.t[k])) / a;
    EXPECT_NEAR(r.y[k](0, 0), exact, kExact) << "t = " << r.t[k];
  }
}

TEST(Step, MimoShapeAndValues) {
  // Diagonal A: y(t) = C A^{-1} (e^{A t} - I) B + D, entry by entry.
  Eigen::MatrixXd A = Eigen::Vector2d(-1.0, -3.0).asDiagonal();
  Eigen::MatrixXd B(2, 3), C(4, 2), D(4, 3);
  B << 1.0, 0.0, 2.0, 0.5, -1.0, 1.0;
  C << 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, -1.0;
  D.setZero();
  D(2, 1) = 0.25;
  const StateSpace sys = Ss(A, B, C, D);
  const StepResponse r = Step(sys, 4.0, 41);
  ASSERT_EQ(r.t.size(), 41u);
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    ASSERT_EQ(r.y[k].rows(), 4);
    ASSERT_EQ(r.y[k].cols(), 3);
    const double t = r.t[k];
    const Eigen::MatrixXd Phi =
        Eigen::Vector2d((std::exp(-t) - 1.0) / -1.0, (std::exp(-3.0 * t) - 1.0) / -3.0)
            .asDiagonal();
    const Eigen::MatrixXd expected = C * Phi * B + D;
    EXPECT_LT((r.y[k] - expected).cwiseAbs().maxCoeff(), kExact) << "t = " << t;
  }
  EXPECT_EQ(r.y[0], D);  // y(0) = D u
  EXPECT_THROW(Step(sys, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(Step(sys, 1.0, 1), std::invalid_argument);
}

TEST(Step, StaticGain) {
  const StepResponse r = Step(StateSpace::Gain(M1(-2.0)), 1.0, 3);
  for (const auto& y : r.y) EXPECT_EQ(y(0, 0), -2.0);
}

// ---- horizon -----------------------------------------------------------------------------

TEST(DefaultStepHorizon, Rule) {
  // Poles -1, -3, -0.5 +- 2j: slowest decay 0.5 -> T = 8 / 0.5 = 16.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  A(0, 0) = -1.0;
  A(1, 1) = -3.0;
  A.block(2, 2, 2, 2) << -0.5, 2.0, -2.0, -0.5;
  const StateSpace sys = Ss(A, Eigen::MatrixXd::Ones(4, 1), Eigen::MatrixXd::Ones(1, 4), M1(0.0));
  EXPECT_NEAR(DefaultStepHorizon(sys), 16.0, kExact);
  // An unstable pole +2 caps it at 10 / 2 = 5.
  A(1, 1) = 2.0;
  EXPECT_NEAR(DefaultStepHorizon(Ss(A, sys.B, sys.C, sys.D)), 5.0, kExact);
  // A pure integrator (no stable or unstable pole): 10 s.
  EXPECT_NEAR(DefaultStepHorizon(Ss(M1(0.0), M1(1.0), M1(1.0), M1(0.0))), 10.0, kExact);
}

// ---- metrics -----------------------------------------------------------------------------

TEST(StepMetrics, FirstOrderAnalytic) {
  // a/(s + a): y = 1 - e^{-a t}. 10% at ln(10/9)/a, 90% at ln(10)/a: rise ln(9)/a;
  // |y - 1| = e^{-a t} = 0.02 at ln(50)/a; no overshoot.
  const double a = 2.0;
  const StepMetrics m = ComputeStepMetrics(Ss(M1(-a), M1(1.0), M1(a), M1(0.0)));
  EXPECT_NEAR(m.rise_time, std::log(9.0) / a, kGrid);
  EXPECT_NEAR(m.settling_time, std::log(50.0) / a, kGrid);
  EXPECT_EQ(m.overshoot_percent, 0.0);
  EXPECT_NEAR(m.final_value, 1.0, kExact);
  EXPECT_NEAR(m.steady_state_error, 0.0, kExact);
  // Monotone: the peak is the last sample, 1 - e^{-8} at the horizon 8/a.
  EXPECT_NEAR(m.peak, 1.0 - std::exp(-8.0), kExact);
  EXPECT_NEAR(m.peak_time, 8.0 / a, kExact);
}

TEST(StepMetrics, SecondOrderUnderdampedAnalytic) {
  // wn^2/(s^2 + 2 zeta wn s + wn^2), zeta < 1: overshoot exp(-zeta pi / sqrt(1 - zeta^2)),
  // peak time pi / wd with wd = wn sqrt(1 - zeta^2) (e.g. Ogata, Modern Control Engineering,
  // sec. 5-3). Rise and settling times have no closed form; the reference is the analytic
  // response y(t) = 1 - e^{-zeta wn t} (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t) solved by
  // bisection.
  for (double zeta : {0.1, 0.3, 0.6}) {
    const double wn = 2.5;
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    const StepMetrics m = ComputeStepMetrics(SecondOrder(wn, zeta));
    const double os = std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(m.overshoot_percent, 100.0 * os, 100.0 * kGrid) << zeta;  // percent
    EXPECT_NEAR(m.peak, 1.0 + os, kGrid) << zeta;
    EXPECT_NEAR(m.peak_time, kPi / wd, kPeakTime) << zeta;
    EXPECT_NEAR(m.final_value, 1.0, kExact);

    auto y = [&](double t) {
      return 1.0 - std::exp(-zeta * wn * t) *
                       (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
    };
    // Rise: first crossings of 0.1 and 0.9 lie before the first peak, where y is increasing.
    const double t10 = Bisect([&](double t) { return y(t) - 0.1; }, 0.0, kPi / wd);
    const double t90 = Bisect([&](double t) { return y(t) - 0.9; }, 0.0, kPi / wd);
    EXPECT_NEAR(m.rise_time, t90 - t10, kGrid) << zeta;
    // Settling: the last time |y - 1| = 0.02, found by scanning back from far out with a
    // step much finer than the half period, then bisecting.
    const double h = 1e-3 / wn;
    double t = 40.0 / (zeta * wn);
    while (std::abs(y(t - h) - 1.0) <= 0.02) t -= h;
    const double ts = Bisect([&](double s) { return std::abs(y(s) - 1.0) - 0.02; }, t - h, t);
    EXPECT_NEAR(m.settling_time, ts, kGrid) << zeta;
  }
}

TEST(StepMetrics, FeedthroughAnalytic) {
  // (s + 2)/(s + 1) = 1 + 1/(s + 1): y = 2 - e^{-t}, y(0) = 1 = D, final value 2.
  // With stepinfo's y_init = 0: the 10% level (0.2) is already met at t = 0, the 90% level
  // (1.8) at e^{-t} = 0.2: rise ln 5; settled when e^{-t} = 0.02 * 2: ln 25.
  const StateSpace sys = Ss(M1(-1.0), M1(1.0), M1(1.0), M1(1.0));
  const StepResponse r = Step(sys, 1.0, 2);
  EXPECT_EQ(r.y[0](0, 0), 1.0);
  const StepMetrics m = ComputeStepMetrics(sys);
  EXPECT_NEAR(m.final_value, 2.0, kExact);
  EXPECT_NEAR(m.steady_state_error, 1.0, kExact);
  EXPECT_NEAR(m.rise_time, std::log(5.0), kGrid);
  EXPECT_NEAR(m.settling_time, std::log(25.0), kGrid);
  EXPECT_EQ(m.overshoot_percent, 0.0);
}

TEST(StepMetrics, NegativeGainKeepsShapeMetrics) {
  // -wn^2/(...): the same rise/settling/overshoot as +wn^2/(...), peak |y|, final value -1.
  StateSpace pos = SecondOrder(1.5, 0.4);
  StateSpace neg = pos;
  neg.C = -neg.C;
  const StepMetrics a = ComputeStepMetrics(pos);
  const StepMetrics b = ComputeStepMetrics(neg);
  EXPECT_NEAR(b.final_value, -1.0, kExact);
  EXPECT_NEAR(b.steady_state_error, 2.0, kExact);
  EXPECT_NEAR(b.overshoot_percent, a.overshoot_percent, kExact);
  EXPECT_NEAR(b.rise_time, a.rise_time, kExact);
  EXPECT_NEAR(b.settling_time, a.settling_time, kExact);
  EXPECT_NEAR(b.peak, a.peak, kExact);
}

TEST(StepMetrics, UnstableIsUndefined) {
  const StepMetrics m = ComputeStepMetrics(Ss(M1(0.5), M1(1.0), M1(1.0), M1(0.0)));
  EXPECT_TRUE(std::isnan(m.rise_time));
  EXPECT_TRUE(std::isnan(m.settling_time));
  EXPECT_TRUE(std::isnan(m.overshoot_percent));
  EXPECT_TRUE(std::isnan(m.final_value));
  EXPECT_TRUE(std::isinf(m.peak));
  // An integrator (pole at 0) does not converge either.
  EXPECT_TRUE(std::isnan(ComputeStepMetrics(Ss(M1(0.0), M1(1.0), M1(1.0), M1(0.0))).final_value));
}

TEST(StepMetrics, FromResponseDataAndErrors) {
  // Hand-made samples: 0, 0.5, 1.2, 1.0, 1.0 at t = 0..4 against final value 1:
  // 10% reached at 0.2, 90% at 1 + 0.4/0.7 (linear interpolation); leaves the 2% band last
  // on [2, 3] where |y - 1| goes 0.2 -> 0: at t = 2 + 0.18/0.2 = 2.9. The peak and the
  // overshoot come from the parabola through the three samples around the largest.
  StepResponse r;
  for (int k = 0; k < 5; ++k) r.t.push_back(k);
  for (double v : {0.0, 0.5, 1.2, 1.0, 1.0}) r.y.push_back(M1(v));
  const StepMetrics m = ComputeStepMetrics(r, 1.0);
  EXPECT_NEAR(m.rise_time, 1.0 + 0.4 / 0.7 - 0.2, kExact);
  EXPECT_NEAR(m.settling_time, 2.9, kExact);
  // Parabola through (1, 0.5), (2, 1.2), (3, 1.0), x = t - 2:
  // q(x) = 1.2 + p1 x + p2 x^2 with p2 = (-0.2 - 0.7)/2 = -0.45, p1 = -0.2 + 0.45 = 0.25,
  // x* = 0.25 / 0.9, peak 1.2 + 0.25^2 / 1.8.
  EXPECT_NEAR(m.peak_time, 2.0 + 0.25 / 0.9, kExact);
  EXPECT_NEAR(m.peak, 1.2 + 0.0625 / 1.8, kExact);
  EXPECT_NEAR(m.overshoot_percent, 100.0 * (0.2 + 0.0625 / 1.8), kExact);
  // Not settled at the end: NaN settling time.
  r.y.back() = M1(1.1);
  EXPECT_TRUE(std::isnan(ComputeStepMetrics(r, 1.0).settling_time));
  EXPECT_THROW(ComputeStepMetrics(StateSpace::Gain(Eigen::MatrixXd::Ones(2, 1))),
               std::invalid_argument);
}

}  // namespace
}  // namespace ftc::lti
