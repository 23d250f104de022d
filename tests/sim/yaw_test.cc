// Closed-loop flight at a yaw other than 0 on every airframe of the registry: the position loop
// must be yaw-invariant (eq. 16; the erratum in runtime/include/ftc/ftc_law.h). With eq. (16)
// read literally (commands rotated) the hexa runs from a 0.5 m offset crashed at psi_r = 0.3,
// 0.5, 1.0 and 1.57 (recovered at 0 and 3.0), and a hexa hovering at psi_r = 0.5 crashed after
// a 0.5 LAE on rotor 1, which it survives at psi_r = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/airframes.h"
#include "sim/run.h"
#include "sim/scenario.h"

namespace ftc::sim {
namespace {

Scenario OffsetHover(const std::string& airframe, double yaw) {
  Scenario s;
  s.name = "yaw_offset";
  s.airframe = airframe;
  s.controller = ControllerKind::kFtc;
  s.duration_s = 12.0;
  s.reference.type = ReferenceSpec::Type::kHover;
  s.reference.point[0] = 1.0;
  s.reference.point[1] = -1.0;
  s.reference.point[2] = 2.0;
  s.reference.yaw = yaw;
  // Start 0.5 m off in x and y, already at the reference yaw: only the position loop acts.
  s.has_initial = true;
  s.initial_position[0] = 1.5;
  s.initial_position[1] = -0.5;
  s.initial_position[2] = 2.0;
  s.initial_yaw = yaw;
  return s;
}

TEST(YawInvariance, OffsetHoverRecoversAtAnyYaw) {
  // Pass criterion: the run's own recovery verdict (within 0.1 m over the last second, no
  // crash) at every yaw and on every airframe; and the recovery time within 1 s of the yaw-0
  // run's (the loop is the same up to a rotation; the rotors are not symmetric under every
  // rotation, hence a margin, not equality).
  for (const AirframeEntry& af : Airframes()) {
    const Metrics m0 = RunScenario(OffsetHover(af.name, 0.0), RunOptions{false, 1}).metrics;
    ASSERT_TRUE(m0.recovered) << af.name << " at yaw 0";
    for (double yaw : {0.5, 1.5707963267948966, -2.0, 3.0}) {
      const Metrics m = RunScenario(OffsetHover(af.name, yaw), RunOptions{false, 1}).metrics;
      EXPECT_FALSE(m.crashed) << af.name << " yaw " << yaw << ": " << m.crash_reason;
      EXPECT_TRUE(m.recovered) << af.name << " yaw " << yaw;
      EXPECT_NEAR(m.recovery_time_s, m0.recovery_time_s, 1.0) << af.name << " yaw " << yaw;
    }
  }
}

TEST(YawInvariance, RotorFaultAtYawHalfRadian) {
  // The hand-written scenario that exposed the bug: hexa hovering at psi_r = 0.5 loses half of
  // rotor 1 at 4 s. FTC must recover to 0.1 m, as it does at psi_r = 0.
  for (double yaw : {0.0, 0.5}) {
    Scenario s = OffsetHover("hexa", yaw);
    s.has_initial = false;
    s.duration_s = 20.0;
    s.faults.push_back(Fault{0, 0.5, 4.0, 0.0});
    const Metrics m = RunScenario(s, RunOptions{false, 1}).metrics;
    EXPECT_FALSE(m.crashed) << "yaw " << yaw << ": " << m.crash_reason;
    EXPECT_TRUE(m.recovered) << "yaw " << yaw;
  }
}

}  // namespace
}  // namespace ftc::sim
