// ftc::AirframeData (values in an object) against the generated header type with the same
// numbers: the controllers are bit-identical over a closed-loop fault flight, also with every
// gain surface padded to degree 6; values that fail airframe_values_ok give kBadConfig and an
// all-zero, finite command.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "test_util.h"

namespace {
using namespace ftc_test;

template <int D>
using HexaData = ftc::AirframeData<Hexa::kNumRotors, D>;

template <int R, int C, int R2>
void copy2(const double (&from)[R][C], double (&to)[R2][C]) {
  static_assert(R <= R2);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) to[i][j] = from[i][j];
}
template <int K>
void copy1(const double (&from)[K], double (&to)[K]) {
  for (int i = 0; i < K; ++i) to[i] = from[i];
}

// The header's numbers in an AirframeData whose surfaces have degree D (>= the header's).
template <int D>
HexaData<D> data_of_header() {
  HexaData<D> d;
  d.kMass = Hexa::kMass;
  d.kGravity = Hexa::kGravity;
  copy1(Hexa::kInertia, d.kInertia);
  copy1(Hexa::kMomentLimit, d.kMomentLimit);
  copy2(Hexa::kBca, d.kBca);
  copy2(Hexa::kBcaPinv, d.kBcaPinv);
  copy2(Hexa::kLaeToLve, d.kLaeToLve);
  d.kRotorThrustMin = Hexa::kRotorThrustMin;
  d.kRotorThrustMax = Hexa::kRotorThrustMax;
  d.kThrustCoefficient = Hexa::kThrustCoefficient;
  d.kRotorSpeedMax = Hexa::kRotorSpeedMax;
  d.kMotorTimeConstant = Hexa::kMotorTimeConstant;
  d.kCommandFilterTau = Hexa::kCommandFilterTau;
  copy2(Hexa::kXPitchGains, d.kXPitchGains);
  copy2(Hexa::kYRollGains, d.kYRollGains);
  copy2(Hexa::kZGains, d.kZGains);
  copy2(Hexa::kPsiGains, d.kPsiGains);
  copy2(Hexa::kMracAref, d.kMracAref);
  copy2(Hexa::kMracB, d.kMracB);
  copy2(Hexa::kMracBr, d.kMracBr);
  copy2(Hexa::kMracP, d.kMracP);
  copy1(Hexa::kMracGamma, d.kMracGamma);
  d.kMracThetaMax = Hexa::kMracThetaMax;
  d.kMracProjEpsilon = Hexa::kMracProjEpsilon;
  return d;
}

// Steps both controllers on the same measured state (the header controller's flight, rotor 1
// losing 60 % at step 400) and requires byte-identical commands and statuses at every step.
template <typename AF>
void expect_identical(const AF& data, int steps) {
  ftc::ControllerConfig<double> cfg;
  cfg.fdd = ftc::FddMode::kExternal;
  ftc::Controller<double, Hexa> a(cfg);
  ftc::Controller<double, AF> b(data, cfg);
  ASSERT_TRUE(b.config_status().ok());
  ftc_example::Plant<Hexa> plant;
  plant.pos[2] = 1.0;
  plant.set_hover_speed();
  a.reset(read<double>(plant));
  b.reset(read<double>(plant));
  const ftc::Reference<double> r{{0.0, 0.0, 1.0}, 0.0};
  ftc::Command<double, 6> ca{}, cb{};
  double lae[6] = {};
  for (int k = 0; k < steps; ++k) {
    if (k == 400) lae[0] = plant.lae[0] = 0.6;
    a.set_external_lae(lae);
    b.set_external_lae(lae);
    const auto s = read<double>(plant);
    const ftc::Status sa = a.step(s, r, ca);
    const ftc::Status sb = b.step(s, r, cb);
    ASSERT_EQ(sa.bits(), sb.bits()) << "step " << k;
    ASSERT_EQ(std::memcmp(&ca, &cb, sizeof ca), 0) << "step " << k;
    plant.advance(ca.rotor_speed, cfg.dt);
  }
}

TEST(AirframeData, BitIdenticalToTheHeaderWithTheSameNumbers) {
  expect_identical(data_of_header<Hexa::kXPitchDegree>(), 2000);
}

TEST(AirframeData, PaddingTheSurfacesWithZeroRowsIsExact) {
  static_assert(Hexa::kXPitchDegree < 6 && Hexa::kZDegree < 6);
  expect_identical(data_of_header<6>(), 2000);
}

TEST(AirframeData, BadValuesGiveBadConfigAndAZeroCommand) {
  const auto good = data_of_header<6>();
  auto check = [](const HexaData<6>& d, const char* what) {
    ftc::Controller<double, HexaData<6>> c(d);
    EXPECT_TRUE(c.config_status().has(ftc::StatusBit::kBadConfig)) << what;
    const ftc::VehicleState<double> s{{0, 0, 1}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    const ftc::Reference<double> r{{0, 0, 1}, 0};
    ftc::Command<double, 6> out{};
    EXPECT_TRUE(c.step(s, r, out).has(ftc::StatusBit::kBadConfig)) << what;
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(out.thrust[i], 0.0) << what;
      EXPECT_EQ(out.rotor_speed[i], 0.0) << what;
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto d = good;
  d.kMass = 0.0;
  check(d, "zero mass");
  d = good;
  d.kXPitchGains[3][1] = nan;
  check(d, "NaN gain");
  d = good;
  d.kMracP[2][2] = std::numeric_limits<double>::infinity();
  check(d, "infinite P");
  d = good;
  d.kRotorThrustMax = d.kRotorThrustMin;
  check(d, "empty thrust range");
  d = good;
  d.kThrustCoefficient = -1.0;
  check(d, "negative k_T");
  d = good;
  d.kMomentLimit[1] = 0.0;
  check(d, "zero moment limit");
  d = good;
  d.kMracGamma[0] = -1.0;
  check(d, "negative Gamma");
  ftc::Controller<double, HexaData<6>> ok(good);
  EXPECT_TRUE(ok.config_status().ok());
}

}  // namespace
