// Flying airframe values (sim/airframe_values.h) instead of a compiled header: with the numbers
// of a committed header, every metric of every flight of the verification fault set is
// bit-identical to the registry's flight of that header (hexacopter and quadrotor, so two
// rotor counts of the dispatch); values that cannot be flown are rejected with the reason.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "generated/hexa.hpp"
#include "generated/quad_x.hpp"
#include "sim/airframes.h"
#include "sim/fault_set.h"

namespace ftc::sim {
namespace {

void ExpectSameFlights(const AirframeValues& values) {
  const AirframeEntry* e = FindAirframe(values.name);
  ASSERT_NE(e, nullptr) << values.name;
  const auto faults = VerificationFaultSet(values.name, values.num_rotors);
  const auto compiled = FlyFaultSet(faults);
  const auto flown = FlyFaultSet(faults, values);
  ASSERT_EQ(compiled.size(), flown.size());
  for (std::size_t i = 0; i < compiled.size(); ++i) {
    const Metrics& a = compiled[i].metrics;
    const Metrics& b = flown[i].metrics;
    SCOPED_TRACE(compiled[i].name);
    EXPECT_EQ(a.crashed, b.crashed);
    EXPECT_EQ(a.recovered, b.recovered);
    // Exact: the same operations on the same numbers (tolerance 0).
    EXPECT_EQ(a.max_position_error_m, b.max_position_error_m);
    EXPECT_EQ(a.rms_position_error_m, b.rms_position_error_m);
    EXPECT_EQ(a.final_position_error_m, b.final_position_error_m);
    EXPECT_EQ(a.max_tilt_deg, b.max_tilt_deg);
    EXPECT_EQ(a.control_steps, b.control_steps);
    EXPECT_EQ(a.step_errors, b.step_errors);
  }
}

TEST(AirframeValues, HexaFliesBitIdenticallyToItsHeader) {
  ExpectSameFlights(AirframeValues::OfHeader<ftc_generated::hexa::Airframe>());
}

TEST(AirframeValues, QuadXFliesBitIdenticallyToItsHeader) {
  ExpectSameFlights(AirframeValues::OfHeader<ftc_generated::quad_x::Airframe>());
}

TEST(AirframeValues, ValuesThatCannotBeFlownAreRejected) {
  const AirframeValues good = AirframeValues::OfHeader<ftc_generated::hexa::Airframe>();
  const Scenario s = VerificationFaultSet("hexa", 6).front();
  auto expect_throw = [&](const AirframeValues& v, const std::string& what) {
    try {
      (void)RunScenario(s, v);
      ADD_FAILURE() << "no exception for " << what;
    } catch (const std::invalid_argument& ex) {
      EXPECT_NE(std::string(ex.what()).find(what), std::string::npos) << ex.what();
    }
  };
  AirframeValues v = good;
  v.num_rotors = 3;
  expect_throw(v, "3 rotors");
  v.num_rotors = kMaxRotors + 1;
  expect_throw(v, "4 to 12 can be flown");
  v = good;
  v.x_pitch.assign(kMaxValuesDegree + 2, std::vector<double>(5, 0.0));
  expect_throw(v, "loop x_pitch has degree 7 > 6");
  v = good;
  v.z[0].push_back(1.0);
  expect_throw(v, "loop z needs 3 gains per row, row 0 has 4");
  v = good;
  v.psi.clear();
  expect_throw(v, "loop psi has no gains");
}

TEST(AirframeValues, ValuesTheControllerRejectsFall) {
  AirframeValues v = AirframeValues::OfHeader<ftc_generated::hexa::Airframe>();
  v.mrac_p[0][0] = -std::numeric_limits<double>::infinity();
  const RunResult r = RunScenario(VerificationFaultSet("hexa", 6).front(), v);
  EXPECT_TRUE(r.metrics.crashed);  // the kBadConfig command is zero thrust
  EXPECT_EQ(r.metrics.crash_reason, "ground");
  EXPECT_EQ(r.metrics.step_errors, r.metrics.control_steps);
}

}  // namespace
}  // namespace ftc::sim
