#pragma once
// `ftcsynth sof --plants FILE [--plant NAME] [--order K] [--json] [--starts N] [--seed S]
// [--threads T] [--solver slsqp|ipopt] [--path P] [--time-limit S] [--checkpoint FILE]
// [--reference FILE] [--quiet]`:
// static-output-feedback (order 0) or
// order-K H-infinity synthesis (synth/benchmark/sof.h) on every plant of a plants JSON file
// (synth/benchmark/lft_plant.h, the COMPleib export format), or on the one named.
//
// Text output: one line per plant with the re-certified norm ||lft(P, K)||_inf, the wall
// seconds and the gain; with --json one list
//   [{"name": "AC2", "nx": 5, "order": 0, "norm": 0.1115, "seconds": 0.05, "K": [[...]]}, ...]
// (an unstable result has "norm": "inf"; order > 0 adds "controller": {A, B, C, D}).
// A bad file, an unknown plant or a bad option value is an io::InputError (exit 2).
//
// Path: --path auto (the default) tunes a plant stored in triplet form ("format": "coo, 0-based",
// the large HF2D plants) with the sparse solver (synth/benchmark/sparse_sof.h) and every other
// plant with the dense SolveSof; --path dense / --path sparse force one of them (the sparse one
// only for order 0). A sparse result's JSON adds "path": "sparse", "nonzeros", "certified"
// (dense Hamiltonian certificate: norm within 2e-10 of the H-infinity norm, stability decided
// by it) or, above its threshold, "norm_kind": "sampled lower bound" (a value of sigma_max
// attained at peak_frequency; stability then by the argument principle, sparse_sof.h),
// "open_loop_unstable", "closed_loop_unstable" (that count), "abscissa" (Arnoldi) and
// "time_limit_reached". --time-limit S: the sparse path's search stops after S wall seconds per
// plant (phase 2, and phase 1 where sparse_sof.h says; SparseSofOptions::time_limit_seconds,
// default 480; 0: no limit); an error with --path dense, which has no limit.
// --checkpoint FILE (the dense path and one plant only, else an io::InputError): every
// evaluation is recorded in FILE, and a run on the same FILE replays them and computes on from
// where the earlier run stopped, with the result of one run without a stop
// (synth/goals/evaluation_memo.h); a FILE of another plant or build is an io::InputError.

#include <cstdint>
#include <string>

namespace ftc::cli {

struct SofCommandOptions {
  std::string plants_path;
  std::string plant;  // empty: every plant
  int order = 0;
  bool json = false;
  bool quiet = false;      // no progress lines on stderr when true
  int random_starts = -1;  // < 0: the defaults of benchmark::SofOptions and SparseSofOptions
  long long seed = -1;     // < 0: the default
  int threads = 0;
  std::string solver = "slsqp";
  std::string path = "auto";  // auto, dense or sparse
  // --time-limit: seconds (> 0), 0 for no limit; used only when time_limit_given.
  double time_limit = 0.0;
  bool time_limit_given = false;
  // A file of reference results (synth/benchmark/reference_results.h, e.g. HIFOO's): the text
  // output becomes a Markdown table beside them (norms, ratio, seconds, totals), the JSON items
  // get "reference_norm" and "reference_seconds". Empty: none.
  std::string reference_path;
  // --checkpoint FILE: the dense path's evaluation memo (benchmark::SofOptions::checkpoint) for
  // the one plant tuned; the JSON item gets "replayed" and "computed". Empty: none.
  std::string checkpoint;
};

struct SofOutcome {
  std::string text;         // what to print on stdout
  bool all_stable = false;  // every plant got a stabilising controller
};

SofOutcome RunSofCommand(const SofCommandOptions& options);

}  // namespace ftc::cli
