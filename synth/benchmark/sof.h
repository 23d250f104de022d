#pragma once
// Static-output-feedback (and fixed-order) H-infinity synthesis on a plant in LFT form
// (lft_plant.h) with the general tuner (synth/tuner), as HIFOO (Burke, Henrion, Lewis,
// Overton, "HIFOO - a MATLAB package for fixed-order controller design and H-infinity
// optimization", IFAC ROCOND 2006) poses it:
//
//   minimise over K   || T_zw(K) ||_inf,   T_zw = lft(P, K),   u = K y,
//   subject to        A + B2 K C2 stable (spectral abscissa <= -min_decay).
//
// The tuning problem has one design point: K (nu x ny) fully free with x = vec(K) (column-
// major: x[c * nu + r] = K(r, c)), one soft goal ||T_zw||_inf (goals::Goal with a kGain
// requirement and no weight on the plain plant) and the tuner's stability constraint.
//
// Algorithm (per start: HIFOO's two phases with the tuner between them):
//   starts: start 0 is K = 0; starts 1..random_starts have entries K_ij = start_scale * N(0, 1)
//           drawn in order from one std::mt19937_64 seeded with `seed`.
//   phase 1 (only for a start whose closed loop is not stable with margin): minimise the
//           spectral abscissa alpha(K) = max Re eig(A + B2 K C2) by BFGS with a weak-Wolfe line
//           search (A. S. Lewis and M. L. Overton, "Nonsmooth optimization via quasi-Newton
//           methods", Math. Prog. 141, 2013: HIFOO's own method), stopping as soon as
//           alpha <= -stabilise_margin * max(1, max|eig(A)|). While BFGS stalls above that
//           target (no descent gradient, e.g. a multiple eigenvalue at the origin for K = 0),
//           up to stabilise_retries more runs from K + sigma N(0, I), sigma = start_scale *
//           max(1, |K|_inf) (a generator seeded with (seed, start)); the lowest alpha is kept.
//   phase 2: tuner::Tune from that point (random_starts = 0 inside the tuner: the starts are
//           ours), the epigraph problem on a frequency grid, certified with exact norms and
//           refined at the certified peaks.
//   phase 3: BFGS with the weak-Wolfe line search on the exact norm
//           f(K) = ||T_zw(K)||_inf (+inf unless alpha(K) < -min_decay and |K_ij| <= gain_bound),
//           gradient at the peak frequency (goal.h CertifiedWithGradient), from the tuner's
//           point (from the phase-1 point if the tuner ended unstable): HIFOO's optimisation
//           phase, which keeps descending on the nonsmooth max where SLSQP on the grid
//           constraints stops (on its x tolerance, or at a grid that hides a peak). It also
//           stops when its last polish_window iterations together lowered f by at most
//           polish_window_progress (relative; nonsmooth_bfgs.h). Kept when
//           it lowers the certified norm; it and the cycles below stop at polish_floor times
//           the start's first phase-3 norm (a norm that falls that far tends to an infimum 0
//           that no gain attains). While it lowers the tuner's norm by more than
//           polish_cycle_gain, up to polish_cycles more cycles of phase 2 (from the polished
//           point, its peak frequency added to the grid) and phase 3: BFGS stops at a kink
//           where several peaks are equal, which the pointwise epigraph resolves.
//   prune:   cycle 0 (phases 1 to 3 above) runs for every start first; a start that is then
//           unstable or above prune_ratio times the best stable start's norm does no further
//           cycles (a multistart that abandons dominated starts; the decision reads every
//           start's cycle-0 value, so it does not depend on the thread count).
//   restarts: then `restarts` more starts from the best point so far perturbed by
//           restart_scale |K|_inf N(0, I) (a generator seeded with (seed, restart)): a
//           basin-hopping step (D. J. Wales and J. P. K. Doye, "Global optimization by
//           basin-hopping", J. Phys. Chem. A 101, 1997) for plants whose starts end in
//           different local minima; each runs phases 1 to 3 with their cycles as a start.
//           Skipped when two or more stable starts end within restart_agreement of the best
//           (that minimum is the one that several random starts find already).
//   result:  the best start by (stable, smallest certified norm, lowest index), restarts
//           included (they follow the starts in the index order).
// Starts run on `threads` threads; every start is computed independently and the choice is
// ordered, so the result (the bytes of K) is the same for any thread count.
//
// Dynamic output feedback of order k > 0, by the standard augmentation: with the controller
//   dx_K = A_K x_K + B_K y,   u = C_K x_K + D_K y,
// the augmented plant (state [x; x_K], controls [dx_K; u], measurements [x_K; y])
//   A_a  = [A 0; 0 0_k],   B1_a = [B1; 0],   B2_a = [0 B2; I_k 0],
//   C1_a = [C1 0],         D12_a = [0 D12],  C2_a = [0 I_k; C2 0],   D21_a = [0; D21]
// closed by the static gain K_a = [A_K B_K; C_K D_K] ((k + nu) x (k + ny)) has exactly the
// closed loop of the plant with that k-th order controller. SolveSof tunes K_a; the
// controller is returned as a state-space system too.

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "synth/benchmark/lft_plant.h"
#include "synth/lti/state_space.h"
#include "synth/tuner/inner_solver.h"

namespace ftc::benchmark {

struct SofOptions {
  int order = 0;          // controller order k (0: static output feedback)
  int random_starts = 4;  // besides the start K = 0
  std::uint64_t seed = 1;
  int threads = 0;                 // 0: std::thread::hardware_concurrency()
  double start_scale = 1.0;        // standard deviation of the random starts' entries
  double gain_bound = 1e4;         // |K_ij| <= gain_bound
  double min_decay = 1e-7;         // stability: max Re(p) <= -min_decay (the tuner's default)
  double stabilise_margin = 1e-3;  // phase 1 stops at alpha <= -margin * max(1, max|eig(A)|)
  int stabilise_retries = 4;       // phase 1 from perturbed points while above the target
  int grid_points = 40;            // log-spaced points per decade range (plus DC and |poles|)
  // Inner solver: SLSQP, x tolerance 1e-8 (1e-7, the tuner default, stops AC1 at 2.5e-8),
  // stopped when 50 evaluations lower the best value by at most 0.1 % (inner_solver.h): a
  // round that crawls at the evaluation limit hands over to the next round or the polish.
  tuner::InnerOptions inner{tuner::Solver::kSlsqp, 400, 1e-8, 50, 1e-3};
  bool pointwise_epigraph = true;  // one constraint per grid frequency (tuner.h)
  int exact_peak_from_round = 2;   // then the exact norm as a row too (tuner.h)
  int max_refinements = 4;
  // Phase 3 (0 iterations: off): BFGS on the exact norm from each stable start's tuner
  // point, stopping after polish_stall consecutive steps that each lower the norm by at most
  // polish_tolerance (relative).
  int polish_iterations = 300;
  double polish_tolerance = 1e-7;
  int polish_stall = 5;
  double polish_floor = 1e-6;  // phase 3 stops below this times the start's first norm
  int polish_restarts = 1;     // BFGS restarts from H = I on a stall (then it stops)
  // And when the last polish_window iterations together lowered the norm by at most
  // polish_window_progress (relative; nonsmooth_bfgs.h, 0: off): a polish that crawls, e.g.
  // toward the 300-iteration limit (IH, 110 gains). A window of 30 lost ROC8's minimum
  // (3.85 instead of 3.775, HIFOO 3.768); 50 keeps it.
  int polish_window = 50;
  double polish_window_progress = 1e-3;
  // Further cycles of (tuner from the polished point with its peak frequency on the grid,
  // then polish), while the polish lowers the tuner's norm by more than polish_cycle_gain
  // (relative).
  int polish_cycles = 2;
  double polish_cycle_gain = 1e-3;
  // Dominated starts: after every start's cycle 0 (phases 1 to 3), a start that is unstable
  // or whose certified norm is above prune_ratio times the best stable start's does no further
  // cycles (0: off).
  double prune_ratio = 2.0;
  // Restarts from the best start's point perturbed by restart_scale |K|_inf N(0, I) (seeded
  // with (seed, restart)), each run as one more start (0: none).
  // Only when fewer than two stable starts end within restart_agreement (relative) of the
  // best one.
  int restarts = 2;
  double restart_scale = 0.1;
  double restart_agreement = 1e-3;
  // Progress lines, called from one thread at a time, never when null.
  std::function<void(const std::string&)> progress;
  // A checkpoint: the file of an evaluation memo (synth/goals/evaluation_memo.h) that records
  // every goal and abscissa evaluation of the run. Run again on the same file (after a stop or
  // a kill), SolveSof replays the recorded evaluations and computes on from where the earlier
  // run stopped: the same result, bit for bit, as one run without a stop (SolveSof's decisions
  // read no clock). Any options may change between the runs (evaluations the runs share are
  // replayed). The file is tied by its fingerprint to the plant (with its order's
  // augmentation), the version and the build (FTC_BUILD_ID: compiler, build type), and
  // refused with goals::EvaluationMemoError for another; within one version, a changed source
  // is caught where the first replayed value of a kind differs. Empty: none.
  std::string checkpoint;
};

struct SofResult {
  Eigen::MatrixXd K;           // the static gain on the (augmented) plant
  lti::StateSpace controller;  // order k: (A_K, B_K, C_K, D_K); order 0: the gain K
  double norm = 0.0;           // lti::HinfNorm(lft(P, K)): re-certified; +inf if unstable
  double peak_frequency = 0.0;
  double tuner_norm = 0.0;  // the tuner's certified worst soft value
  bool stable = false;
  double seconds = 0.0;  // wall time of SolveSof
  int best_start = 0;    // 0..random_starts: a start; above: a restart (sof.h)
  int evaluations = 0;   // epigraph evaluations over all starts
  // With a checkpoint: the evaluations replayed from it and those computed (and recorded).
  long replayed = 0;
  long computed = 0;
};

// The checkpoint fingerprint of a plant (SofOptions::checkpoint): the augmented plant of
// `order` (goals::PlantFingerprint), the version and the build's identity (ftc_version.h).
std::uint64_t SofCheckpointFingerprint(const LftPlant& plant, int order);

// The augmented plant of order k (k = 0 returns the plant). Throws std::invalid_argument for
// k < 0.
LftPlant AugmentForOrder(const LftPlant& plant, int order);

// The frequency grid SolveSof uses for a plant: 0, then grid_points log-spaced points from
// 0.01 to 100 times the range of the open-loop pole magnitudes (1 rad/s where A has only
// poles at the origin), then the pole magnitudes themselves: of every pole while at most
// kMaxGridPoles lie in the upper half-plane, else of kMaxGridPoles representative ones
// (lti::RepresentativePoles: one per half-power band, lightly damped first). Each grid point
// costs an O(nx^2 nw) evaluation per tuner evaluation, so a plant of hundreds of poles would
// otherwise put hundreds of points on the grid (nx + 40 for the HF2D plants of 256 to 541
// states); the exact-norm certificate and its peaks added to the grid, not the grid, make the
// result.
inline constexpr int kMaxGridPoles = 64;
std::vector<double> SofFrequencyGrid(const LftPlant& plant, int grid_points);

SofResult SolveSof(const LftPlant& plant, const SofOptions& options);

// The starts of SolveSof and SolveSparseSof (n = nu ny gain entries): start 0 is K = 0, then
// `random_starts` points with entries clamp(start_scale N(0, 1), +-gain_bound), drawn in order
// from one std::mt19937_64 seeded with `seed` (the same for any thread count).
std::vector<Eigen::VectorXd> SofStartPoints(int n, int random_starts, double start_scale,
                                            double gain_bound, std::uint64_t seed);

}  // namespace ftc::benchmark
