// Simulator speed: a 20 s scenario at 1 kHz (plant RK4 step 1 ms) with the runtime controller in
// the loop every step and the full log kept in memory. Reports the speed-up over real time
// (simulated seconds per wall-clock second) as the counter "x_real_time".
#include <benchmark/benchmark.h>

#include <string>

#include "sim/run.h"
#include "sim/scenario.h"

namespace {

void BM_Scenario(benchmark::State& state, const char* file, ftc::sim::ControllerKind k,
                 bool keep_log = true) {
  ftc::sim::Scenario s = ftc::sim::LoadScenario(std::string(FTC_SOURCE_DIR) + "/sim/scenarios/" + file);
  s.controller = k;
  s.duration_s = 20.0;
  s.step_s = 0.001;
  s.control_period_s = 0.001;
  ftc::sim::RunOptions opt;
  opt.keep_log = keep_log;
  double simulated = 0.0;
  for (auto _ : state) {
    const ftc::sim::RunResult r = ftc::sim::RunScenario(s, opt);
    benchmark::DoNotOptimize(r.metrics.rms_position_error_m);
    simulated += r.metrics.simulated_s;
  }
  state.counters["x_real_time"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_Scenario, case1_ftc_mrac, "case1.yaml", ftc::sim::ControllerKind::kFtcMrac)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, case2_ftc, "case2.yaml", ftc::sim::ControllerKind::kFtc)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, case3_ftc_mrac, "case3.yaml", ftc::sim::ControllerKind::kFtcMrac)
    ->Unit(benchmark::kMillisecond);
// The same without the log: the cost of keeping it in memory.
BENCHMARK_CAPTURE(BM_Scenario, case1_ftc_mrac_nolog, "case1.yaml",
                  ftc::sim::ControllerKind::kFtcMrac, false)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
