// ftcsim: runs one simulation scenario (sim/scenarios/*.yaml) and prints its metrics. Parses
// arguments and calls the library (sim/run.h). Exit status: 0 the run was simulated (whatever
// its verdict), 2 bad input (command line, scenario file, or an --out directory that cannot be
// written), reported as one line on stderr; 3 an internal error.
//
//   ftcsim --scenario sim/scenarios/case1.yaml [--controller nominal|ftc|ftc+mrac]
//          [--out DIR] [--json]
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <system_error>

#include "sim/run.h"
#include "sim/scenario.h"
#include "synth/io/atomic_write.h"
#include "synth/io/input_error.h"

namespace {
constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 3;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ftcsim: closed-loop simulation of a fault scenario with the ftc runtime"};
  std::string scenario_path, controller, out_dir;
  bool json = false;
  app.add_option("--scenario", scenario_path, "Scenario file, e.g. sim/scenarios/case1.yaml")
      ->required();
  app.add_option("--controller", controller, "nominal, ftc or ftc+mrac (default: the file's)");
  app.add_option("--out", out_dir, "Directory for the CSV log (must exist)");
  app.add_flag("--json", json, "Print the metrics as one JSON object");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "ftcsim: error: %s (see --help)\n", e.what());
    return kExitBadInput;
  }
  try {
    ftc::sim::Scenario sc = ftc::sim::LoadScenario(scenario_path);
    if (!controller.empty()) {
      const auto k = ftc::sim::ParseControllerKind(controller);
      if (!k) {
        std::fprintf(stderr, "ftcsim: error: --controller: '%s' is not nominal, ftc or ftc+mrac\n",
                     controller.c_str());
        return kExitBadInput;
      }
      sc.controller = *k;
    }
    ftc::sim::RunOptions opt;
    opt.keep_log = !out_dir.empty();
    const ftc::sim::RunResult r = ftc::sim::RunScenario(sc, opt);
    std::string csv_path;
    if (!out_dir.empty()) {
      std::string ctl = r.controller;
      for (char& c : ctl)
        if (c == '+') c = '_';
      csv_path = out_dir + "/" + r.scenario + "_" + ctl + ".csv";
      ftc::io::WriteFileAtomically(csv_path, ftc::sim::LogCsv(r));
    }
    if (json) {
      std::printf("%s\n", ftc::sim::MetricsJson(r).c_str());
    } else {
      const ftc::sim::Metrics& m = r.metrics;
      std::printf("%s: airframe %s, controller %s, fdd %s, %.3f s simulated\n", r.scenario.c_str(),
                  r.airframe.c_str(), r.controller.c_str(), r.fdd.c_str(), m.simulated_s);
      if (m.crashed)
        std::printf("  CRASHED at %.3f s (%s)\n", m.crash_time_s, m.crash_reason.c_str());
      if (m.recovered)
        std::printf("  recovered to within %.2f m, %.3f s after the last fault\n",
                    sc.recovery_tolerance_m, m.recovery_time_s);
      else
        std::printf("  not recovered to within %.2f m\n", sc.recovery_tolerance_m);
      std::printf("  after the fault (t >= %.3f s): position error RMS %.4f m, max %.4f m; "
                  "contour error RMS %.4f m, max %.4f m\n",
                  m.fault_time_s, m.rms_position_error_m, m.max_position_error_m,
                  m.rms_contour_error_m, m.max_contour_error_m);
      std::printf("  final position error %.4f m, max tilt %.2f deg, controller errors %ld\n",
                  m.final_position_error_m, m.max_tilt_deg, m.step_errors);
      if (!csv_path.empty()) std::printf("  log: %s\n", csv_path.c_str());
    }
    return 0;
  } catch (const ftc::io::InputError& e) {
    std::fprintf(stderr, "ftcsim: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::system_error& e) {
    std::fprintf(stderr, "ftcsim: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ftcsim: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
