#pragma once
// `ftcsynth --config FILE`: tunes every loop of the configuration (design/synthesis.h), then
// scores the result like `ftcsynth evaluate` (the paper's Tables 2 and 3) and reports.

#include <string>

namespace ftc::cli {

struct SynthesizeOptions {
  std::string config_path;
  bool json = false;
  bool quiet = false;
  int random_starts = -1;      // < 0: the default
  long long seed = -1;         // < 0: the default
  int threads = 0;
  std::string solver = "slsqp";
  std::string gains_out;       // when set, the tuned gains are written there (YAML, atomic)
  std::string output_dir;      // when set, the header and report go there (same file names)
  std::string report_dir;      // when set, the plots (synth/report/plots.h) go there
};

struct SynthesizeOutcome {
  std::string text;   // what to print on stdout
  bool feasible = false;
};

// Throws io::InputError for bad files or options.
SynthesizeOutcome RunSynthesizeCommand(const SynthesizeOptions& options);

}  // namespace ftc::cli
