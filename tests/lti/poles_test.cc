#include "synth/lti/poles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ftc::lti {
namespace {

// Eigenvalues of small, well-conditioned matrices: a few ulps times ||A||.
constexpr double kEigTol = 1e-12;

// Companion form of s^2 + 2 zeta wn s + wn^2 (reference: the poles are
// -zeta wn +- j wn sqrt(1 - zeta^2), the textbook second-order system).
Eigen::MatrixXd SecondOrder(double zeta, double wn) {
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 1.0, -wn * wn, -2.0 * zeta * wn;
  return A;
}

TEST(Poles, SecondOrderAnalytic) {
  const double zeta = 0.4, wn = 3.0;
  const Eigen::VectorXcd p = Poles(SecondOrder(zeta, wn));
  ASSERT_EQ(p.size(), 2);
  const double re = -zeta * wn, im = wn * std::sqrt(1.0 - zeta * zeta);
  // Sorted by real part, then imaginary part: the pair comes as (re - j im, re + j im).
  EXPECT_NEAR(p(0).real(), re, kEigTol);
  EXPECT_NEAR(p(0).imag(), -im, kEigTol);
  EXPECT_NEAR(p(1).real(), re, kEigTol);
  EXPECT_NEAR(p(1).imag(), im, kEigTol);
  // The two members of a pair come from one Schur block: exact conjugates.
  EXPECT_EQ(p(0), std::conj(p(1)));
}

TEST(Poles, SortedByRealThenImaginary) {
  // Block diagonal with eigenvalues 3, -1.5, 2 +- 5j, -1 +- 2j, 0.5 (known by construction).
  // Real parts are distinct: equal real parts are ordered by rounding (see poles.h).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(7, 7);
  A(0, 0) = 3.0;
  A(1, 1) = -1.5;
  A.block(2, 2, 2, 2) << 2.0, 5.0, -5.0, 2.0;
  A.block(4, 4, 2, 2) << -1.0, 2.0, -2.0, -1.0;
  A(6, 6) = 0.5;
  // An orthogonal similarity keeps the eigenvalues but hides the structure.
  const Eigen::MatrixXd Qm =
      Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd::Random(7, 7)).householderQ();
  const Eigen::VectorXcd p = Poles(Eigen::MatrixXd(Qm * A * Qm.transpose()));
  const std::complex<double> expected[] = {{-1.5, 0}, {-1, -2}, {-1, 2}, {0.5, 0},
                                           {2, -5},   {2, 5},   {3, 0}};
  ASSERT_EQ(p.size(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(std::abs(p(i) - expected[i]), 0.0, 10 * kEigTol) << "pole " << i;
  }
}

TEST(Poles, StateSpaceOverloadAndEmpty) {
  const StateSpace sys = StateSpace::Make(SecondOrder(0.5, 2.0), Eigen::MatrixXd::Ones(2, 1),
                                          Eigen::MatrixXd::Ones(1, 2), Eigen::MatrixXd::Zero(1, 1));
  EXPECT_EQ(Poles(sys), Poles(sys.A));
  EXPECT_EQ(Poles(Eigen::MatrixXd(0, 0)).size(), 0);
}

TEST(Poles, RejectsBadInput) {
  EXPECT_THROW(Poles(Eigen::MatrixXd::Ones(2, 3)), std::invalid_argument);
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  A(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Poles(A), std::invalid_argument);
}

TEST(Damp, SecondOrderGivesZetaAndWn) {
  const double zeta = 0.3, wn = 7.0;
  const std::vector<PoleInfo> d = Damp(SecondOrder(zeta, wn));
  ASSERT_EQ(d.size(), 2u);
  for (const PoleInfo& i : d) {
    EXPECT_NEAR(i.damping, zeta, kEigTol);
    EXPECT_NEAR(i.natural_frequency, wn, kEigTol * wn);
  }
  EXPECT_LT(d[0].pole.imag(), 0.0);  // tie in wn keeps the Poles() order
}

TEST(Damp, MatlabConventionsForRealZeroAndImaginaryPoles) {
  // diag(-2, 3, 0) and the undamped oscillator s^2 + 4 (poles +-2j).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5, 5);
  A(0, 0) = -2.0;
  A(1, 1) = 3.0;
  A(2, 2) = 0.0;
  A.block(3, 3, 2, 2) = SecondOrder(0.0, 2.0);
  const std::vector<PoleInfo> d = Damp(A);
  ASSERT_EQ(d.size(), 5u);
  // Sorted by wn: 0, then -2 and +-2j (wn = 2; ties keep Poles() order: -2, -2j, 2j), then 3.
  EXPECT_EQ(d[0].pole, std::complex<double>(0.0, 0.0));
  EXPECT_EQ(d[0].natural_frequency, 0.0);
  EXPECT_EQ(d[0].damping, -1.0);  // MATLAB: -cos(angle(0)) = -1
  EXPECT_NEAR(d[1].pole.real(), -2.0, kEigTol);
  EXPECT_NEAR(d[1].damping, 1.0, kEigTol);  // stable real pole
  EXPECT_NEAR(d[2].natural_frequency, 2.0, kEigTol);
  EXPECT_NEAR(d[2].damping, 0.0, kEigTol);  // imaginary axis
  EXPECT_NEAR(d[3].damping, 0.0, kEigTol);
  EXPECT_NEAR(d[4].pole.real(), 3.0, kEigTol);
  EXPECT_NEAR(d[4].damping, -1.0, kEigTol);  // unstable real pole
  EXPECT_NEAR(d[4].natural_frequency, 3.0, kEigTol);
  EXPECT_NEAR(MinDamping(A), -1.0, kEigTol);
}

TEST(Damp, UnstableComplexPairHasNegativeDamping) {
  // s^2 - 2 s + 5: poles 1 +- 2j, wn = sqrt(5), zeta = -1/sqrt(5) (hand computation).
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 1.0, -5.0, 2.0;
  for (const PoleInfo& i : Damp(A)) {
    EXPECT_NEAR(i.natural_frequency, std::sqrt(5.0), kEigTol);
    EXPECT_NEAR(i.damping, -1.0 / std::sqrt(5.0), kEigTol);
  }
}

TEST(SpectralAbscissa, AnalyticCases) {
  EXPECT_NEAR(SpectralAbscissa(SecondOrder(0.5, 2.0)), -1.0, kEigTol);  // -zeta wn
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
  A.diagonal() << -5.0, -0.25, -3.0;
  EXPECT_NEAR(SpectralAbscissa(A), -0.25, kEigTol);
  EXPECT_EQ(SpectralAbscissa(Eigen::MatrixXd(0, 0)), -std::numeric_limits<double>::infinity());
}

TEST(IsStable, StrictInequalityWithDecay) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, 2);
  A.diagonal() << -2.0, -1.45;
  EXPECT_TRUE(IsStable(A));
  EXPECT_TRUE(IsStable(A, 1.4));
  EXPECT_FALSE(IsStable(A, 1.5));  // the paper's decay 1.45 does not meet 1.5 (docs/errata.md)
  EXPECT_FALSE(IsStable(SecondOrder(0.0, 1.0)));  // poles on the imaginary axis
  EXPECT_FALSE(IsStable(Eigen::MatrixXd::Zero(1, 1)));
  EXPECT_TRUE(IsStable(Eigen::MatrixXd(0, 0)));
}

// RepresentativePoles (the cap on pole-frequency sampling of HinfNorm and SolveSof).
using Poles_t = std::vector<std::complex<double>>;
double DampingOf(const std::complex<double>& p) {
  return std::abs(p) > 0.0 ? std::abs(p.real()) / std::abs(p) : 1.0;
}

TEST(RepresentativePoles, AllUpperHalfPlanePolesInOrderUpToTheCap) {
  const Poles_t poles{{-1, -2}, {-3, 0}, {-1, 2}, {-0.5, 0}, {0, 0}};
  const Poles_t upper{{-3, 0}, {-1, 2}, {-0.5, 0}, {0, 0}};
  EXPECT_EQ(RepresentativePoles(poles, 4), upper);
  EXPECT_EQ(RepresentativePoles(poles, 100), upper);
  EXPECT_TRUE(RepresentativePoles(poles, 0).empty());
  EXPECT_TRUE(RepresentativePoles({}, 3).empty());
  EXPECT_THROW(RepresentativePoles(poles, -1), std::invalid_argument);
}

TEST(RepresentativePoles, AboveTheCapOnePerHalfPowerBandLightlyDampedFirst) {
  // 60 real poles log-spaced over 6 decades (a factor 1.26 apart) and 20 light resonances at
  // 1..20 rad/s (zeta = 0.01, 2 to 100 % apart: each its own band).
  Poles_t poles;
  for (int k = 0; k < 60; ++k) poles.push_back({-std::pow(10.0, -2.0 + 0.1 * k), 0.0});
  for (int k = 1; k <= 20; ++k) {
    const double zeta = 0.01, wn = k;
    poles.push_back({-zeta * wn, wn * std::sqrt(1 - zeta * zeta)});
  }
  const Poles_t kept = RepresentativePoles(poles, 79);
  ASSERT_LE(kept.size(), 79u);
  // The resonances come first (lowest damping), all of them.
  for (int k = 0; k < 20; ++k) EXPECT_NEAR(std::abs(kept[k]), k + 1.0, 1e-12) << k;
  // Covering: every pole lies within a factor 1 + min(zeta, 1/2) (its own damping) of a kept
  // pole (relative slack 1e-12 for the rounding of logarithms).
  for (const auto& p : poles) {
    bool covered = false;
    for (const auto& k : kept) {
      covered = covered || std::abs(std::log(std::abs(p) / std::abs(k))) <=
                               std::log1p(std::min(DampingOf(p), 0.5)) + 1e-12;
    }
    EXPECT_TRUE(covered) << p;
  }
  // No two kept poles share a band: each lies outside the band (of its own damping) of every
  // pole kept before it, so the 60 real poles are thinned (to at most 6 / log10(1.5) + 1 = 35).
  int real_kept = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    real_kept += kept[i].imag() == 0.0 ? 1 : 0;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT(std::abs(std::log(std::abs(kept[i]) / std::abs(kept[j]))),
                std::log1p(std::min(DampingOf(kept[i]), 0.5)))
          << i << " " << j;
    }
  }
  EXPECT_LE(real_kept, 35);
  // With a small cap, the least damped first.
  const Poles_t two = RepresentativePoles(poles, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(DampingOf(two[0]), 0.01, 1e-12);
  EXPECT_NEAR(DampingOf(two[1]), 0.01, 1e-12);
}

}  // namespace
}  // namespace ftc::lti
