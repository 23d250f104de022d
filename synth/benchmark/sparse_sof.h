#pragma once
// Static-output-feedback H-infinity synthesis on a large sparse plant (sparse_lft_plant.h; the
// COMPleib HF2D plants, 256 to 4,489 states): the problem of sof.h,
//
//   minimise over K   || T_zw(K) ||_inf,   u = K y,   subject to A + B2 K C2 stable,
//
// with nothing of size nx^2 formed: every solve goes through a sparse LU of A - sigma I or of
// jwI - A that does not depend on K, and the rank-nu update B2 K C2 through
// Sherman-Morrison-Woodbury (lti::SparseLowRankEigs, lti::SparseFrequencyResponse). Memory:
// the plant, one LU of A - s I per tracked shift s (at most max_tracked_shifts per start), and
// one LU of jwI - A per frequency of the set Omega below (at most max_frequencies per start),
// O(nonzeros of the LU factors) in all.
//
// Algorithm (per start; HIFOO's two phases, Burke, Henrion, Lewis, Overton, IFAC ROCOND 2006,
// with a sampled objective):
//   open loop: the eigenvalues of A in Re s > 0 found by lti::ScanRightEigenvalues (K = 0,
//            shifts 0, j w_k and w_k up to the spectral radius bound, scan_per_decade per
//            decade); P is their number (pairs counted twice; an unstable eigenvalue that the
//            scan does not find is missed, and the count of Z below is then wrong), a0 the
//            rightmost of them and of the eigenvalues of A nearest 0.
//   shift:   sigma = max(a0, 0) + max(1, |a0|), right of a0, so that the eigenvalues nearest
//            sigma are the rightmost of those near the real axis.
//   abscissa alpha(K): the rightmost, over the tracked shifts, of the SparseEigsOptions::wanted
//            eigenvalues of A + B2 K C2 nearest each shift, by shift-invert Arnoldi
//            (sparse_eigs.h says what this does and does not check), with its gradient from the
//            left and right eigenvectors: phase 1's objective, and a row of phase 2's epigraph
//            step. The tracked shifts are sigma,
//            the open-loop scan's shifts off the real axis that found an unstable eigenvalue,
//            and those that phase 1 adds (below), at most max_tracked_shifts.
//   stable:  by the argument principle, det(sI - A_cl) = det(sI - A) det(I - K T22(s)),
//            T22 = C2 (sI - A)^{-1} B2 (ny x nu, independent of K, kept per sampled frequency):
//            Z = P - (change of arg det(I - K T22(jw)) over 0 <= w < inf) / pi closed-loop
//            eigenvalues in Re s > 0, with P the open-loop count above. The phase is sampled on
//            a log grid (nyquist_points_per_decade) and bisected wherever two consecutive values
//            of d are not within half their modulus of each other; past |A|_2 + 2 |K| |C2| |B2|
//            the tail is bounded (|K T22| <= 1/2). Around every lightly damped eigenvalue
//            a + jb of A that Arnoldi saw at K = 0 (near 0 and in the open-loop scan;
//            |a| < 0.26 b, the grid's relative spacing) the grid gets samples at b and
//            b +- |a| 2^k: T22 has a resonance of width about |a| there, which the log grid
//            steps over (a stable pair at -0.05 +- 60j, made unstable by the gain, was counted
//            Z = 0). A numerical test, not a proof: a winding between two samples that pass the
//            chord test is not seen, nor a resonance of an eigenvalue that Arnoldi missed. The
//            test is "stable" for Z = 0 and |K_ij| <= gain_bound. It decides +inf in f below
//            and the reported stability above the dense certificate's threshold.
//   starts:  start 0 is K = 0; starts 1..random_starts have K_ij = start_scale N(0, 1), drawn in
//            order from one std::mt19937_64 seeded with `seed` (as SolveSof), so that start s
//            does not depend on how many follow it. By default (random_starts < 0) the depth
//            decides: 4 random starts up to deep_max_states (the dense path's default, sof.h,
//            and its start points), 1 above. Why: where phase 2 ends depends on where phase 1
//            left it, and phase 1 ends in a basin set by the start (a generated plant of 144
//            states: 96.8 from the first two starts, 32.1 from the fourth, 46.1 from the dense
//            path's first two; docs/decisions.md); on the medium HF2D plants (256-541
//            states) a start costs 10-75 s of CPU, on the large ones 20 s to 5 minutes, and
//            two starts take HF2D5 (4,489 states) most of its 10 minutes.
//   phase 1: where alpha(K) > target = -stabilise_margin max(1, |a0|) or K is not stable,
//            nonsmooth BFGS on alpha (tuner::Bfgs, Lewis-Overton) until alpha <= target. When
//            alpha <= target but the argument principle counts Z != 0, Arnoldi is blind to
//            eigenvalues far from every tracked shift (HF2D_IS3: a pair at 16.1 +- 43.7j
//            under the first gain, the shift 2.58): lti::ScanRightEigenvalues at K (shifts
//            sigma + j w_k and sigma + w_k, up to the spectral radius bound, until Z are found)
//            adds the shifts that see them, and BFGS runs again on the larger set (at most
//            max_tracked_shifts scans per run). While the result is not stable, up to
//            stabilise_retries more such runs from K + s N(0, I), s = start_scale
//            max(1, |K|_inf), a generator seeded with (seed, start).
//            Fallback: where these runs end with a K that is not stable and the plant has at
//            most dense_stabilise_max_states states, phase 1 runs again from the start point,
//            with the same retries, on the dense abscissa: the rightmost eigenvalue of the
//            dense A + B2 K C2 (goals::ClosedLoopSpectralAbscissa, an O(nx^3) eigenvalue
//            problem per evaluation), which sees every eigenvalue. Why: BFGS on the tracked
//            eigenvalues can follow a direction that pushes them left while eigenvalues far
//            from every shift move right; the scan runs only once alpha <= target, and each
//            scan may find yet another far eigenvalue (a generated plant of 144 states, three
//            unstable eigenvalues: K driven to the gain bound, a pair at 58.8 +- 166j unseen;
//            the dense abscissa finds a stabilising K, docs/decisions.md). Where the fallback
//            ends unstable too (or the time limit stops it at its start point), the start
//            keeps whichever of the two gains has the lower dense abscissa. A run that the
//            tracked phase 1 stabilises never meets the fallback: its bytes do not change.
//   phase 2: nonsmooth BFGS on f(K) = max_{w in Omega} sigma_max(T_zw(K, jw)) (+inf where
//            K is not stable, above, or some w of Omega is a closed-loop pole), gradient
//            d sigma / dK at the maximising frequency (SparseLftPlant::SigmaGradient, two
//            solves), then (where the depth's epigraph.max_evaluations > 0: the deep search,
//            SparseSearchDepth below) the epigraph step from its point: tuner::SolveInner
//            with the depth's `epigraph` options (SLSQP) on
//              minimise t  s.t.  sigma_max(T_zw(K, j w_k)) / f0 - t <= 0  (w_k in Omega),
//                                alpha(K) + 1e-7 <= 0,
//            f0 the value where the step starts, every peak of Omega a smooth row of its own.
//            BFGS on the max stops at a kink where two peaks of Omega are equal; SQP on the
//            rows moves along it (as the dense path's pointwise epigraph). The solver's best
//            point by its merit order (smallest violation of the abscissa row first, a point
//            that the argument principle finds unstable last) is kept when it lowers f.
//            Omega starts as {0, the peak of a sweep at the phase-1 gain}; every frequency of
//            Omega keeps its LU of jwI - A, so an evaluation costs no factorisation, only
//            Lanczos steps warm-started from that frequency's previous right singular vector.
//            After each round (BFGS and the epigraph step) a sweep (lti::SparseHinfNorm with
//            `sweep` options, no certificate) at its best K; the start keeps the K of the
//            lowest sweep so far. When the sweep's peak exceeds f(K) by more than the relative
//            sweep_gain, its peak and its refined local maxima above half of it join Omega
//            (at most max_frequencies) and the next round starts from the kept K (an outer
//            approximation of the sup over w, at most outer_rounds more rounds).
//   passes:  the deep search runs these rounds twice (SparseSearchDepth::passes), both times
//            from the phase-1 gain, the second on the Omega that the first has grown (and
//            ended after its first round when that Omega is full or agrees with its sweep); each
//            round of a pass starts from that pass's lowest sweep, and the start keeps the
//            lowest sweep of both. Why: from a small Omega (DC and one peak) the first rounds
//            can lower Omega's maximum by raising the gains into the thousands, where the
//            peak moves to high frequency; the rounds that follow start from there and stay
//            (HF2D1_M541 from K = 0: 23852, with |K| at gain_bound). The second pass starts
//            where the first did, with those peaks already in Omega.
//   time:    phase 2 of every start stops once time_limit_seconds of wall time have passed
//            since the call: checked before each round and each BFGS iteration; a round
//            stopped by it skips its epigraph step, and its sweep still decides whether its
//            point is kept (not swept again where the round did not move). The limit is one
//            budget per call: starts that wait for a thread get what is left of it. Phase 1's
//            fallback on dense eigenvalues stops at the limit too (checked before each of its
//            retries and each BFGS iteration), and so does the tracked phase 1 once some
//            other start is stable with a finite first sweep (checked before each BFGS
//            iteration, scan and retry, so a start can overrun the limit by one line search
//            and one scan; a generated plant of 3,025 states: start 1 stable after 39 s,
//            start 0's phase 1 still scanning for far eigenvalues 23 minutes later). The open
//            loop, the tracked phase 1 while no start is stable, and the first sweep of phase
//            2 always run (a stabilising K is the first goal), and so do the choice and the
//            final norm below (at 4,489 states one sweep takes about 10 s). Below the limit
//            the result does not depend on it (the bytes of K are the same for every limit
//            not reached).
//   result:  the start with the smallest kept sweep among the stable ones (lowest index
//            on ties); its K gets lti::SparseHinfNorm with `final_norm` options: certified by
//            the dense Hamiltonian (which also decides stability) up to
//            final_norm.certify_max_states states, above that a sampled value, a lower bound on
//            sup_w sigma_max that is attained at peak_frequency. Its samples include the
//            resonances (SparseHinfNormOptions::resonances) of the eigenvalues of A + B2 K C2
//            that lti::ScanRightEigenvalues at K sees (shifts 0 and j w_k up the imaginary
//            axis): a lightly damped closed-loop pole's peak, narrower than the grid's spacing,
//            is then sampled where the scan found the pole (on HF2D9, 3,481 states, the scan
//            took the final step from 5 to 22 s, beside another job).
// Starts run on `threads` threads, independent of each other below the time limit (past it, a
// start's phase 1 reads whether another is stable, above); the choice reads them in index
// order, so the bytes of K do not depend on the thread count (unless the time limit stops some
// start).

#include <Eigen/Dense>
#include <complex>
#include <cstdint>
#include <functional>
#include <string>

#include "synth/benchmark/sparse_lft_plant.h"
#include "synth/lti/sparse_eigs.h"
#include "synth/lti/sparse_hinf_norm.h"
#include "synth/tuner/inner_solver.h"

namespace ftc::benchmark {

// How far phase 2 searches (header): at most outer_rounds rounds after the first (so
// outer_rounds + 1 in all), an Omega of at most max_frequencies (each keeps one LU of
// jwI - A), and the epigraph step after each BFGS run (epigraph.max_evaluations 0: off). A
// round costs about a second at 256-541 states and about a minute at 4,489 (a sweep of about
// 80 LUs, a few hundred evaluations of a few Lanczos runs each, more as Omega grows). On the
// nine medium HF2D plants the deep search (13 rounds, 24 frequencies, the epigraph step)
// lowered eight norms (HF2D1_M316 and HF2D1_M541 by 7-8 %) and raised one by 0.07 %, at
// 1.3-3.1 times the CPU time; the rounds alone gave HF2D_IS3_M256 most of its gain, the step
// HF2D1_M316 most of its (docs/decisions.md). Its second pass (passes = 2, header) lowered
// HF2D1_M541 by another 10.8 % (HF2D6_M289 from K = 0 by 21 %) at 1.3-3.2 times the CPU time
// of one pass. On the 4,489-state HF2D5 its first six rounds
// took 280 s for start 0 alone, against 493 s for both starts of the whole shallow search
// (7 rounds): two starts of 13 rounds would not fit the large plants' budget of 10 minutes on
// two cores. So plants above deep_max_states keep the shallow search.
struct SparseSearchDepth {
  // Starts besides K = 0 where SparseSofOptions::random_starts < 0 (header, "starts").
  int random_starts = 1;
  int outer_rounds = 6;
  int max_frequencies = 12;
  int passes = 1;  // passes of the rounds from the phase-1 gain (header, phase 2)
  // SLSQP with the dense path's settings (sof.h) where on: x tolerance 1e-8, stopped when 50
  // evaluations lower the best value by at most 0.1 %.
  tuner::InnerOptions epigraph{tuner::Solver::kSlsqp, 0, 1e-8, 50, 1e-3};

  static SparseSearchDepth Deep() {
    SparseSearchDepth d;
    d.random_starts = 4;
    d.outer_rounds = 12;
    d.max_frequencies = 24;
    d.epigraph.max_evaluations = 400;
    d.passes = 2;
    return d;
  }
};

struct SparseSofOptions {
  int random_starts = -1;  // besides the start K = 0; < 0: the depth's (header, "starts")
  std::uint64_t seed = 1;
  int threads = 0;  // 0: std::thread::hardware_concurrency()
  double start_scale = 1.0;
  double gain_bound = 1e4;
  double stabilise_margin = 1e-3;  // phase 1 stops at alpha <= -margin max(1, |a0|)
  int stabilise_iterations = 100;
  int stabilise_retries = 4;
  // The scan for eigenvalues that Arnoldi near the tracked shifts does not see
  // (lti::ScanRightEigenvalues: shifts per decade) and the most shifts a start tracks.
  int scan_per_decade = 4;
  int max_tracked_shifts = 6;
  // Phase 1's fallback on dense eigenvalues (header, "phase 1"), for plants of at most this
  // many states (0: never), with BFGS runs of at most this many iterations and no stall test
  // (as the dense path's phase 1, sof.cc).
  int dense_stabilise_max_states = 600;
  int dense_stabilise_iterations = 300;
  // Phase 2: BFGS stops after bfgs_stall steps that each lower f by at most bfgs_tolerance
  // (relative), with one restart from H = I (tuner::Bfgs).
  int bfgs_iterations = 200;
  double bfgs_tolerance = 1e-6;
  int bfgs_stall = 5;
  double sweep_gain = 1e-4;
  // How far phase 2 searches: `deep` for plants of at most deep_max_states states, `shallow`
  // above (see SparseSearchDepth).
  int deep_max_states = 600;
  SparseSearchDepth deep = SparseSearchDepth::Deep();
  SparseSearchDepth shallow;
  int nyquist_points_per_decade = 10;  // the argument principle's first grid
  lti::SparseHinfNormOptions sweep = DefaultSweep();
  lti::SparseHinfNormOptions final_norm;  // the defaults: dense certificate up to 600 states
  lti::SparseEigsOptions eigs;
  // Lanczos tolerance of the objective's sigma_max (the value is then exact to about its
  // square; the singular vectors, and so the gradient, to about it).
  double lanczos_tolerance = 1e-8;
  // Wall seconds from the call after which phase 2 stops, and phase 1's fallback and, once
  // another start is stable, its tracked BFGS (header, "time"; > 0, inf: no limit). The
  // default keeps a run within 10 minutes: the largest HF2D plants (4,489 states) take 5
  // minutes on two quiet cores, 10 beside another job of two threads.
  double time_limit_seconds = 480.0;
  // The clock of the limit: seconds, read once at the call's start and at every check, from
  // every start's thread at once (so it must be thread-safe). Null: std::chrono::steady_clock.
  // Another clock makes the stop deterministic (a test's clock that ticks once per reading
  // stops the search at a given check, with one thread).
  std::function<double()> clock;
  // Progress lines, called from one thread at a time, never when null.
  std::function<void(const std::string&)> progress;

  static lti::SparseHinfNormOptions DefaultSweep() {
    lti::SparseHinfNormOptions o;
    o.certify_max_states = 0;
    o.refine_tolerance = 1e-4;
    return o;
  }
};

struct SparseSofResult {
  Eigen::MatrixXd K;
  // lti::SparseHinfNorm of the returned closed loop (final_norm options): norm, peak_frequency,
  // certified (dense certificate ran), stability_checked and stable (by that certificate).
  lti::SparseHinfNormResult hinf;
  double norm = 0.0;  // hinf.norm; +inf where the certificate found the loop unstable
  double peak_frequency = 0.0;
  bool certified = false;
  // Stability: by the dense certificate where it ran, else by the argument principle (Z = 0).
  bool stable = false;
  // alpha(K)'s eigenvalue: Arnoldi near the tracked shifts, or the dense rightmost eigenvalue
  // where the best start's phase 1 fell back on the dense eigenvalues.
  std::complex<double> abscissa_eigenvalue;
  double open_loop_abscissa = 0.0;  // a0
  int open_loop_unstable = 0;       // P: eigenvalues of A in Re > 0 found by the scan
  int closed_loop_unstable = -1;    // Z by the argument principle (-1: not decided)
  double shift = 0.0;               // sigma
  double objective = 0.0;           // the best start's max(f on Omega, last sweep)
  int best_start = 0;
  bool time_limit_reached = false;  // time_limit_seconds stopped some start (phase 1 or 2)
  int evaluations = 0;              // objective evaluations (phases 1 and 2) over all starts
  // Sparse LU factorisations of jwI - A over all starts (sweeps and argument principle
  // included; the LUs of A - s I for Arnoldi and the scans are not counted).
  long factorizations = 0;
  double seconds = 0.0;  // wall time
};

SparseSofResult SolveSparseSof(const SparseLftPlant& plant, const SparseSofOptions& options);

}  // namespace ftc::benchmark
