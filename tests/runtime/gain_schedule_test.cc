// Gain surfaces (paper sections 3.1 and 5): Horner evaluation against the explicit sum, the
// published numbers, and the nominal pole placement of section 3.1.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "test_util.h"

namespace {
using namespace ftc_test;

// Explicit sum_j K_j gamma^j with std::pow (independent of the Horner recursion).
template <int D1, int NG>
double explicit_sum(const double (&c)[D1][NG], int g, double gamma) {
  double s = 0;
  for (int j = 0; j < D1; ++j) s += c[j][g] * std::pow(gamma, j);
  return s;
}

TEST(GainSchedule, HornerMatchesExplicitSumDouble) {
  const ftc::GainSchedule<double, Hexa> sched;
  for (double gm : {0.0, 0.1, 0.37, 0.8, 1.0}) {
    const double lve[4] = {0.5 * gm, 0.9 * gm, gm, 0.3 * gm};
    const ftc::LoopGains<double> k = sched.evaluate(lve);
    const double x[5] = {k.kx, k.kxd, k.ktheta, k.kq, k.kix};
    const double y[5] = {k.ky, k.kyd, k.kphi, k.kp, k.kiy};
    const double z[3] = {k.kz, k.kzd, k.kiz};
    const double p[3] = {k.kpsi, k.kr, k.kipsi};
    for (int g = 0; g < 5; ++g) {
      EXPECT_NEAR(x[g], explicit_sum(Hexa::kXPitchGains, g, lve[2]), kTightD);
      EXPECT_NEAR(y[g], explicit_sum(Hexa::kYRollGains, g, lve[1]), kTightD);
    }
    for (int g = 0; g < 3; ++g) {
      EXPECT_NEAR(z[g], explicit_sum(Hexa::kZGains, g, lve[0]), kTightD);
      EXPECT_NEAR(p[g], explicit_sum(Hexa::kPsiGains, g, lve[3]), kTightD);
    }
  }
}

TEST(GainSchedule, PublishedValuesFloat) {
  const ftc::GainSchedule<float, Hexa> sched;
  const float lve[4] = {0.25f, 0.5f, 0.5f, 0.25f};
  const ftc::LoopGains<float> k = sched.evaluate(lve);
  // Section 5, written out by hand at gamma_M = gamma_L = 0.5, gamma_T = gamma_N = 0.25.
  EXPECT_NEAR(D(k.kx), 30.0 + 11.4 * 0.5 - 6.6 * 0.25, kTightF);
  EXPECT_NEAR(D(k.kq), 9.9 + 12.2 * 0.5 + 22.9 * 0.25, kTightF);
  EXPECT_NEAR(D(k.kix), 24.5 - 3.0 * 0.5 - 3.3 * 0.25, kTightF);
  EXPECT_NEAR(D(k.ky), -27.6 - 80.8 * 0.5, kTightF);
  EXPECT_NEAR(D(k.kp), 9.3 + 29.0 * 0.5, kTightF);
  EXPECT_NEAR(D(k.kiy), -21.4 - 61.6 * 0.5, kTightF);
  EXPECT_NEAR(D(k.kzd), 4.4 + 8.2 * 0.25, kTightF);
  EXPECT_NEAR(D(k.kiz), 8.0 + 2.8 * 0.25, kTightF);
  EXPECT_NEAR(D(k.kr), 3.2 + 5.7 * 0.25, kTightF);
  EXPECT_NEAR(D(k.kipsi), 3.2 + 4.5 * 0.25, kTightF);
}

// Section 3.1 / docs/errata.md: the nominal poles [-2.5, -2.25 +- 3.85j, -1.45 +- 1.65j] give
// s^5 + Kq s^4 + Ktheta s^3 + g Kxdot s^2 + g Kx s + g Kix. The published gains are rounded to one
// decimal, so they match to half a unit of the last digit.
TEST(GainSchedule, NominalXPitchGainsPlaceThePublishedPoles) {
  using C = std::complex<double>;
  const C poles[5] = {C(-2.5, 0), C(-2.25, 3.85), C(-2.25, -3.85), C(-1.45, 1.65), C(-1.45, -1.65)};
  C poly[6] = {C(1), C(0), C(0), C(0), C(0), C(0)};  // poly[k]: coefficient of s^(5-k)
  int deg = 0;
  for (const C& p : poles) {
    ++deg;
    for (int k = deg; k >= 1; --k) poly[k] -= p * poly[k - 1];
  }
  const double g = Hexa::kGravity;
  constexpr double kRounding = 0.05 + 1e-9;  // published to 0.1
  EXPECT_NEAR(poly[1].real(), Hexa::kXPitchGains[0][3], kRounding);
  EXPECT_NEAR(poly[2].real(), Hexa::kXPitchGains[0][2], kRounding);
  EXPECT_NEAR(poly[3].real() / g, Hexa::kXPitchGains[0][1], kRounding);
  EXPECT_NEAR(poly[4].real() / g, Hexa::kXPitchGains[0][0], kRounding);
  EXPECT_NEAR(poly[5].real() / g, Hexa::kXPitchGains[0][4], kRounding);
}

}  // namespace
