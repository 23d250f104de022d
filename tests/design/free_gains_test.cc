// A loop with every gain free and no initial point: K = 0 leaves the loop's integrators
// (a triple eigenvalue at the origin) where no start of the epigraph solver reaches stability;
// the tuner's stabilisation phase (synth/tuner/stabilise.h) takes over when no start is stable.
#include <gtest/gtest.h>

#include "synth/config/design_config.h"
#include "synth/design/synthesis.h"

namespace ftc::design {
namespace {

const std::string kRoot = FTC_SOURCE_DIR;

config::DesignConfig FreeAltitudeLoop() {
  return config::LoadDesignConfigString(
      "name: t\nrequirements: " + kRoot +
          "/requirements/medium_multicopter.yaml\nmotor_tau: 0.0125\n"
          "synthesis: {starts: 1, seed: 1, lexicographic_stages: 0}\n"
          "design_gammas: [0, 0.4, 0.8]\nloops:\n  - {name: z, degree: 1}\n",
      "t.yaml");
}

tuner::TunerOptions Options(const config::DesignConfig& c, tuner::TunerOptions::Stabilise s) {
  tuner::TunerOptions o;
  o.random_starts = c.starts;
  o.seed = c.seed;
  o.threads = 1;
  o.lexicographic_stages = c.lexicographic_stages;
  o.stabilise = s;
  return o;
}

TEST(FreeGains, NoStableStartWithoutTheStabilisationPhase) {
  const config::DesignConfig c = FreeAltitudeLoop();
  const SynthesisResult r = Synthesize(c, Options(c, tuner::TunerOptions::Stabilise::kOff));
  EXPECT_FALSE(r.feasible);
  EXPECT_FALSE(r.loops[0].result.certified.stable);
}

TEST(FreeGains, TheStabilisationPhaseGivesAStableCertifiedDesign) {
  const config::DesignConfig c = FreeAltitudeLoop();
  const SynthesisResult r =
      Synthesize(c, Options(c, tuner::TunerOptions::Stabilise::kIfNoStartIsStable));
  ASSERT_TRUE(r.feasible);
  const tuner::TunerResult& t = r.loops[0].result;
  EXPECT_TRUE(t.certified.stable);
  for (double a : t.certified.abscissa) EXPECT_LT(a, 0.0);
  // Tuned after the stabilisation, not merely stabilised: the soft goals end near 1 (1.000
  // measured).
  EXPECT_LT(t.certified.worst_soft, 1.05);
}

}  // namespace
}  // namespace ftc::design
