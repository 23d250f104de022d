// The scenarios beyond the paper's three (sim/scenarios/{octo_two_rotors, quad_x_ramp_wind,
// hexa_circle}.yaml), each with the three controllers. Requirements, not recordings: with FTC
// (and FTC + MRAC) no run crashes; the hover scenarios end within the 0.1 m recovery tolerance;
// the circle is followed within 0.25 m contour RMS (its time-referenced error is the loop's
// lag, about 1.3 m at 0.5 rad/s on a 2 m radius, and is only printed).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/run.h"
#include "sim/scenario.h"

namespace ftc::sim {
namespace {

const std::string kDir = FTC_SOURCE_DIR "/sim/scenarios/";

Metrics RunFile(const std::string& file, ControllerKind c) {
  Scenario s = LoadScenario(kDir + file);
  s.controller = c;
  const RunResult r = RunScenario(s, RunOptions{false, 1});
  const Metrics& m = r.metrics;
  std::printf("%-22s %-8s crashed %d recovered %d (%.2f s) rms %.3f contour %.3f tilt %.1f\n",
              file.c_str(), r.controller.c_str(), m.crashed, m.recovered, m.recovery_time_s,
              m.rms_position_error_m, m.rms_contour_error_m, m.max_tilt_deg);
  return m;
}

TEST(BeyondThePaper, HoverScenariosRecoverWithFtc) {
  for (const char* f : {"octo_two_rotors.yaml", "quad_x_ramp_wind.yaml"}) {
    (void)RunFile(f, ControllerKind::kNominal);
    for (ControllerKind c : {ControllerKind::kFtc, ControllerKind::kFtcMrac}) {
      const Metrics m = RunFile(f, c);
      EXPECT_FALSE(m.crashed) << f;
      EXPECT_TRUE(m.recovered) << f;
    }
  }
}

TEST(BeyondThePaper, CircleWithUncertaintyAndFault) {
  (void)RunFile("hexa_circle.yaml", ControllerKind::kNominal);
  for (ControllerKind c : {ControllerKind::kFtc, ControllerKind::kFtcMrac}) {
    const Metrics m = RunFile("hexa_circle.yaml", c);
    EXPECT_FALSE(m.crashed);
    EXPECT_LT(m.rms_contour_error_m, 0.25);
  }
}

}  // namespace
}  // namespace ftc::sim
