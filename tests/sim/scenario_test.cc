// Scenario files: the shipped cases (sim/scenarios/) load as the paper describes them, faults
// switch on at the right step, bad files are InputErrors with file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "sim/run.h"
#include "sim/scenario.h"
#include "synth/io/input_error.h"

namespace ftc::sim {
namespace {

const std::string kDir = std::string(FTC_SOURCE_DIR) + "/sim/scenarios/";

TEST(Scenario, ShippedCasesLoad) {
  const Scenario c1 = LoadScenario(kDir + "case1.yaml");
  EXPECT_EQ(c1.airframe, "hexa");
  ASSERT_EQ(c1.faults.size(), 2u);
  EXPECT_EQ(c1.faults[0].rotor, 0);
  EXPECT_DOUBLE_EQ(c1.faults[0].lae, 0.2);
  EXPECT_EQ(c1.faults[1].rotor, 1);
  EXPECT_DOUBLE_EQ(c1.faults[1].lae, 0.9);
  double p[3];
  c1.reference.At(3.0, p);
  EXPECT_DOUBLE_EQ(p[2], 1.0);

  const Scenario c2 = LoadScenario(kDir + "case2.yaml");
  EXPECT_EQ(c2.airframe, "hexa_nnppnp");
  ASSERT_EQ(c2.faults.size(), 2u);
  EXPECT_DOUBLE_EQ(c2.faults[0].lae, 1.0);
  EXPECT_DOUBLE_EQ(c2.faults[0].onset_s, 5.0);
  EXPECT_EQ(c2.faults[1].rotor, 2);
  EXPECT_DOUBLE_EQ(c2.faults[1].onset_s, 10.0);
  EXPECT_DOUBLE_EQ(c2.LastFaultTime(), 10.0);

  const Scenario c3 = LoadScenario(kDir + "case3.yaml");
  EXPECT_EQ(c3.airframe, "quad");
  EXPECT_DOUBLE_EQ(c3.mass_scale, 1.5);
  for (double s : c3.inertia_scale) EXPECT_DOUBLE_EQ(s, 1.5);
  c3.reference.At(M_PI / 2, p);
  EXPECT_NEAR(p[0], 0.0, 1e-12);
  EXPECT_NEAR(p[1], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(p[2], 1.5);
  const double on_circle[3] = {0.0, -1.0, 1.5}, inside[3] = {0.3, 0.0, 1.9};
  EXPECT_NEAR(c3.reference.ContourError(on_circle), 0.0, 1e-12);
  EXPECT_NEAR(c3.reference.ContourError(inside), std::hypot(1.0 - 0.3, 0.4), 1e-12);
}

TEST(Scenario, FaultStepRampAndCombination) {
  Fault step{0, 0.4, 2.0, 0.0};
  EXPECT_EQ(step.LaeAt(1.999), 0.0);
  EXPECT_EQ(step.LaeAt(2.0), 0.4);
  Fault ramp{1, 0.8, 1.0, 2.0};
  EXPECT_EQ(ramp.LaeAt(0.5), 0.0);
  EXPECT_NEAR(ramp.LaeAt(2.0), 0.4, 1e-15);
  EXPECT_EQ(ramp.LaeAt(3.5), 0.8);
  Scenario s;
  s.faults = {Fault{0, 0.5, 1.0, 0.0}, Fault{0, 0.5, 2.0, 0.0}, Fault{3, 1.0, 0.0, 0.0}};
  double lae[4];
  s.LaeAt(2.5, 4, lae);
  EXPECT_DOUBLE_EQ(lae[0], 0.75);  // effectiveness 0.5 * 0.5
  EXPECT_EQ(lae[1], 0.0);
  EXPECT_EQ(lae[3], 1.0);
}

TEST(Scenario, FaultReachesThePlantAtItsOnsetStep) {
  Scenario s = LoadScenarioString(
      "name: t\nairframe: hexa\nduration_s: 2\nreference: {type: hover, position: [0, 0, 1]}\n"
      "faults:\n  - {rotor: 2, lae: 0.5, onset_s: 0.75}\n  - {rotor: 4, lae: 0.6, onset_s: 1.0, "
      "ramp_s: 0.5}\n",
      "timing.yaml");
  const RunResult r = RunScenario(s);
  ASSERT_EQ(r.log.size(), 2000u);
  for (const LogRow& row : r.log) {
    const double want2 = row.t >= 0.75 - 1e-12 ? 0.5 : 0.0;
    ASSERT_EQ(row.lae_true[1], want2) << "t = " << row.t;
    const double want4 = row.t < 1.0 ? 0.0 : 0.6 * std::fmin(1.0, (row.t - 1.0) / 0.5);
    ASSERT_NEAR(row.lae_true[3], want4, 1e-12) << "t = " << row.t;
    ASSERT_EQ(row.lae_true[0], 0.0);
  }
  EXPECT_EQ(r.log[749].lae_true[1], 0.0);  // t = 0.749
  EXPECT_EQ(r.log[750].lae_true[1], 0.5);  // t = 0.750
  EXPECT_DOUBLE_EQ(r.metrics.fault_time_s, 0.75);
}

struct BadCase {
  const char* text;
  int line;
  const char* key_part;
};

TEST(Scenario, BadFilesAreInputErrorsWithLineAndKey) {
  const std::string head = "name: bad\nairframe: hexa\nduration_s: 5\n";
  const std::string ref = "reference: {type: hover, position: [0, 0, 1]}\n";
  const BadCase cases[] = {
      {"name: bad\nairframe: hexacopter\nduration_s: 5\n", 2, "airframe"},
      {"name: bad\nairframe: hexa\nduration_s: -1\n", 3, "duration_s"},
      {"name: bad\nairframe: hexa\nduration_s: 5\ncontroler: ftc\n", 4, "controler"},
      {"name: bad\nairframe: hexa\nduration_s: 5\ncontroller: pid\n", 4, "controller"},
      {"name: bad\nairframe: hexa\nduration_s: 5\nfdd: oracle\n", 4, "fdd"},
      {"name: bad\nairframe: hexa\nduration_s: 5\nreference: {type: spiral}\n", 4, "type"},
      {"name: bad\nairframe: hexa\nduration_s: 5\nreference: {type: hover, position: [0, 1]}\n", 4,
       "position"},
      {"name: bad\nairframe: quad\nduration_s: 5\nreference: {type: hover}\nfaults:\n"
       "  - {rotor: 5, lae: 0.2, onset_s: 1}\n",
       6, "rotor"},
      {"name: bad\nairframe: hexa\nduration_s: 5\nreference: {type: hover}\nfaults:\n"
       "  - {rotor: 1, lae: 1.2, onset_s: 1}\n",
       6, "lae"},
      {"name: bad\nairframe: hexa\nduration_s: 5\nreference: {type: hover}\nfaults:\n"
       "  - {rotor: 1, onset_s: 1}\n",
       6, "faults"},
      {"name: bad\nairframe: hexa\nduration_s: 5\nstep_s: 0.001\ncontrol_period_s: 0.0025\n"
       "reference: {type: hover}\n",
       5, "control_period_s"},
      {"name: bad\nairframe: hexa\nduration_s: 5\nreference: {type: hover}\nuncertainty: "
       "{mass_scale: 0}\n",
       5, "mass_scale"},
      {"name: bad\nairframe: hexa\nduration_s: [5\n", 0, ""},
  };
  for (const BadCase& c : cases) {
    try {
      (void)LoadScenarioString(c.text, "bad.yaml");
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.file(), "bad.yaml");
      if (c.line > 0) {
        EXPECT_EQ(e.line(), c.line) << e.what();
      }
      EXPECT_NE(e.key().find(c.key_part), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  (void)head;
  (void)ref;
}

TEST(Scenario, MissingFileIsInputError) {
  EXPECT_THROW((void)LoadScenario("/nonexistent/x.yaml"), io::InputError);
}

}  // namespace
}  // namespace ftc::sim
