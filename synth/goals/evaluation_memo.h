#pragma once
// A record of goal evaluations, in memory and in a file, so that a long deterministic tuning
// run (hours of dense H-infinity synthesis on a plant of 500 states) can be stopped and resumed
// where it stopped, with the result of one uninterrupted run.
//
// Every evaluation that goes through a GoalPlant's memo (goal_plant.h: goal.h's OnGrid,
// OnGridPoints, Certified, CertifiedWithGradient and pole_goal.h's ClosedLoopSpectralAbscissa)
// is a pure function of its key: what is evaluated (the kind, with or without gradient, the
// goal's id and frequency grid) and the gain K, bit for bit. The memo maps each key to the
// values that the evaluation returned. A deterministic run (seeded starts, no clock in its
// decisions) asks the same keys in the same order, so a second run on the same file replays the
// first one up to where it stopped, with the same values bit for bit, then computes on from
// there: its result has the bytes that one uninterrupted run gives.
//
// File (binary, the host's byte order): the 8 bytes "FTCMEMO1", the u64 fingerprint of all
// that the values depend on besides the key (the caller's: the plant, the goal's weights, the
// build's version), then records
//
//   [u32 n][n key bytes][u32 m] m x {f64 value, f64 frequency, i64 rows, i64 cols,
//   rows * cols f64 of dK (column-major)} [u64 FNV-1a of the bytes before it]
//
// Each record is appended and flushed (not synced) when its evaluation returns, so a killed run
// loses at most the evaluations its threads were computing. A record cut short by a kill (the
// bytes end before it does) ends the file: Open truncates the file there and appends after it.
// A complete record that fails its checksum, or whose sizes make no sense, is corruption, not a
// kill: Open refuses the file and leaves it as it is. Open locks the file (flock) for the
// memo's lifetime: a second run on the same file is refused while the first one runs.
//
// Guard against a stale file: two recorded values of each kind of evaluation (MemoKey's kind:
// grid values, with and without gradients, exact values, abscissae) are also recomputed when a
// run replays them, and each must equal its record bit for bit (value, frequency and dK), or
// Lookup throws EvaluationMemoError naming the file: the first one that the run replays (so
// that a stale file is refused before it steers the run) and the first one of the file (so
// that which record is checked does not depend on how the threads of a run interleave: a run
// that meets that key checks it, on any thread count). A file written by a build whose
// arithmetic differs (a change of code, compiler or machine), or for a plant that the
// fingerprint does not distinguish, is refused; a build that differs only in evaluations that
// the check does not meet is not detected.
//
// Thread-safe: evaluations on several threads look up and record concurrently (a key computed
// by two threads at once is recorded once, and both get the recorded values). A failure (a
// stale record, an append that fails) is sticky: every later Lookup and ThrowIfFailed rethrows
// it, so that a failure inside an inner solver's callback, which the solver catches, still ends
// the run.
//
// One memo serves one problem: the keys hold neither the plant nor the goal's weights (the
// fingerprint stands for them), so a memo shared by two plants or two goals of the same id
// would mix their values.

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "synth/goals/weighted_gain_goal.h"

namespace ftc::goals {

// FNV-1a, 64 bits (Fowler, Noll, Vo), continuing from `hash`: the record checksum and the
// fingerprints' hash. Not a cryptographic hash: it detects a torn write, not tampering.
inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
std::uint64_t Fnv1a(const void* data, std::size_t bytes, std::uint64_t hash = kFnvOffset);
// The fingerprint of a plant: its sizes (nx, inputs, outputs, nw, nz) and the bytes of A, B, C
// and D, continuing from `hash`.
std::uint64_t PlantFingerprint(const GoalPlant& plant, std::uint64_t hash = kFnvOffset);

// A memo key: the kind byte, the bytes of `context` (e.g. the goal's id and grid), K's sizes
// and K's bytes.
std::string MemoKey(char kind, const std::string& context, const Eigen::MatrixXd& K);

// Every failure of a memo's file: unreadable, unwritable, not a memo, another fingerprint, a
// stale record. The message names the file.
class EvaluationMemoError : public std::runtime_error {
 public:
  // what(): "evaluation memo PATH: REASON".
  EvaluationMemoError(const std::string& path, const std::string& reason)
      : std::runtime_error("evaluation memo " + path + ": " + reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }  // without the file

 private:
  std::string reason_;
};

class EvaluationMemo {
 public:
  // In memory only (no file).
  EvaluationMemo();
  ~EvaluationMemo();
  EvaluationMemo(const EvaluationMemo&) = delete;
  EvaluationMemo& operator=(const EvaluationMemo&) = delete;

  // The memo of `path`: its records when the file exists (a cut-short tail is truncated), else
  // a new file with its header (also when the file is empty). Throws EvaluationMemoError naming
  // the file when it cannot be read, written or locked (in use by another run), is not a memo
  // file, holds a corrupt record, or was written for another fingerprint.
  static std::shared_ptr<EvaluationMemo> Open(const std::string& path, std::uint64_t fingerprint);

  // The recorded values of `key`, or compute() recorded under it (see the guard above for the
  // two checked values of each kind).
  std::vector<GoalValue> Lookup(const std::string& key,
                                const std::function<std::vector<GoalValue>()>& compute);

  // Rethrows the memo's first failure, if any (see "Thread-safe" above).
  void ThrowIfFailed() const;

  const std::string& path() const;  // empty in memory
  long loaded() const;              // records read from the file by Open
  long dropped_bytes() const;       // bytes of a cut-short tail that Open truncated
  long replayed() const;            // lookups answered from the record
  long computed() const;            // lookups that computed (and recorded) their values

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ftc::goals
