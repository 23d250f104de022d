// The table "Large sparse plants" of bench/compleib/README.md: for each COMPleib HF2D plant
// with K = 0 (the open loop w -> z), the sampled sup_w sigma_max(G(jw)) of lti::SparseHinfNorm
// (grid + golden section: a lower bound on the L-infinity norm, the H-infinity norm when the
// plant is stable) and the dense certificate where nx <= --certify-max-states (every HF2D
// plant checked so far is open-loop unstable, which the certificate reports). Prints a Markdown
// table: plant, states, stored nonzeros, sampled value, peak frequency, certificate, seconds
// (wall, the whole SparseHinfNorm call, certificate included),
// and the process's peak resident memory so far (getrusage; monotone over the run, so run one
// plant per process, --only NAME, for a per-plant figure).
//
//   hf2d_norm_table [--plants FILE] [--only NAME] [--certify-max-states N]
//                   [--gain ROWS | --gains FILE]
//
// --gain "k11 k12; k21 k22" closes the loop with that static gain (nu x ny, rows separated by
// ';') instead of K = 0, for the plants of matching size (use with --only). --gains FILE takes
// each plant's gain from a gains file (synth/benchmark/gain_file.h; K = 0 for a plant it does
// not name), e.g. bench/compleib/data/hf2d_medium_gains.txt.
//
// Default file: bench/compleib/data/hf2d_medium.json (the nine medium plants).
#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "synth/benchmark/gain_file.h"
#include "synth/benchmark/sparse_lft_plant.h"
#include "synth/io/input_error.h"
#include "synth/lti/sparse_hinf_norm.h"

#ifndef FTC_SOURCE_DIR
#define FTC_SOURCE_DIR "."
#endif

int main(int argc, char** argv) {
  std::string plants = FTC_SOURCE_DIR "/bench/compleib/data/hf2d_medium.json", only, gain,
              gains_file;
  ftc::lti::SparseHinfNormOptions options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--plants")
      plants = argv[i + 1];
    else if (a == "--only")
      only = argv[i + 1];
    else if (a == "--certify-max-states")
      options.certify_max_states = std::atoi(argv[i + 1]);
    else if (a == "--gain")
      gain = argv[i + 1];
    else if (a == "--gains")
      gains_file = argv[i + 1];
    else {
      fmt::print(stderr, "unknown option {}\n", a);
      return 2;
    }
  }
  if (!gain.empty() && !gains_file.empty()) {
    fmt::print(stderr, "--gain and --gains exclude each other\n");
    return 2;
  }
  try {
    std::vector<ftc::benchmark::NamedGain> gains;
    if (!gains_file.empty()) gains = ftc::benchmark::LoadGainsFile(gains_file);
    const Eigen::MatrixXd one_gain =
        gain.empty() ? Eigen::MatrixXd()
                     : ftc::benchmark::ParseGainRows(gain, "command line", 0, "--gain");
    const auto all = ftc::benchmark::LoadSparsePlantsFile(plants);
    fmt::print(
        "| plant | states | nonzeros | sampled sup sigma_max | peak w | dense certificate | "
        "seconds | peak RSS MB |\n");
    fmt::print("|---|---|---|---|---|---|---|---|\n");
    for (const auto& p : all) {
      if (!only.empty() && p.name != only) continue;
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(p.nu(), p.ny());
      if (const auto* g = ftc::benchmark::FindGain(gains, p.name)) K = g->K;
      if (one_gain.size() > 0) K = one_gain;
      if (K.rows() != p.nu() || K.cols() != p.ny()) {
        fmt::print(stderr, "the gain for {} is {} x {}; it must be {} x {}\n", p.name, K.rows(),
                   K.cols(), p.nu(), p.ny());
        return 2;
      }
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = ftc::lti::SparseHinfNorm(p.CloseLoop(K), options);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rusage u{};
      getrusage(RUSAGE_SELF, &u);
      fmt::print("| {} | {} | {} | {:.9g} | {:.4g} | {} | {:.2f} | {:.0f} |\n", p.name, p.nx(),
                 p.nonzeros(), r.sampled_norm, r.sampled_peak_frequency,
                 !r.stability_checked ? std::string("not run")
                 : !r.stable          ? std::string("unstable: norm +inf")
                                      : fmt::format("stable, norm <= {:.9g}", r.upper_bound),
                 s, static_cast<double>(u.ru_maxrss) / 1024.0);
      std::fflush(stdout);
    }
  } catch (const ftc::io::InputError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 2;
  }
  return 0;
}
