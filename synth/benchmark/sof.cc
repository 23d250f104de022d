#include "synth/benchmark/sof.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <stdexcept>

#include "ftc_version.h"
#include "synth/goals/evaluation_memo.h"
#include "synth/goals/goal.h"
#include "synth/goals/pole_goal.h"
#include "synth/lti/frequency_response.h"
#include "synth/lti/hinf_norm.h"
#include "synth/lti/poles.h"
#include "synth/parallel/parallel_for.h"
#include "synth/tuner/nonsmooth_bfgs.h"
#include "synth/tuner/tuner.h"

namespace ftc::benchmark {
namespace {

Eigen::MatrixXd Unvec(const Eigen::VectorXd& x, int rows, int cols) {
  return Eigen::Map<const Eigen::MatrixXd>(x.data(), rows, cols);
}

Eigen::VectorXd Vec(const Eigen::MatrixXd& K) {
  return Eigen::Map<const Eigen::VectorXd>(K.data(), K.size());
}

using tuner::Bfgs;
using tuner::BfgsResult;
using tuner::Objective;
using tuner::ValueAt;

ValueAt Abscissa(const goals::GoalPlant& plant, const Eigen::VectorXd& x, int nu, int ny) {
  const goals::SpectralAbscissaValue a =
      goals::ClosedLoopSpectralAbscissa(plant, Unvec(x, nu, ny), true);
  ValueAt r{a.value, Vec(a.dK)};
  if (r.gradient.size() != x.size()) r.gradient = Eigen::VectorXd::Zero(x.size());
  return r;
}

// Phase 1: BFGS on the (nonsmooth) spectral abscissa (HIFOO's stabilisation phase), stopping
// as soon as alpha <= target; the best point seen, clamped to the bounds.
Eigen::VectorXd Stabilise(const goals::GoalPlant& plant, const Eigen::VectorXd& x0, int nu, int ny,
                          double target, double bound, int max_iterations = 300) {
  Eigen::VectorXd best = Bfgs([&](const Eigen::VectorXd& x) { return Abscissa(plant, x, nu, ny); },
                              x0, target, max_iterations)
                             .x;
  for (Eigen::Index i = 0; i < best.size(); ++i) best[i] = std::clamp(best[i], -bound, bound);
  return best;
}

// Better start: stable first, then smaller certified value; ties keep the lower index.
bool Better(const tuner::TunerResult& a, const tuner::TunerResult& b) {
  if (a.certified.stable != b.certified.stable) return a.certified.stable;
  return a.certified.worst_soft < b.certified.worst_soft;
}

}  // namespace

LftPlant AugmentForOrder(const LftPlant& p, int k) {
  if (k < 0) throw std::invalid_argument("AugmentForOrder: order must be >= 0");
  if (k == 0) return p;
  const int nx = p.nx(), nw = p.nw(), nu = p.nu(), nz = p.nz(), ny = p.ny();
  LftPlant a;
  a.name = p.name;
  a.A = Eigen::MatrixXd::Zero(nx + k, nx + k);
  a.A.topLeftCorner(nx, nx) = p.A;
  a.B1 = Eigen::MatrixXd::Zero(nx + k, nw);
  a.B1.topRows(nx) = p.B1;
  a.B2 = Eigen::MatrixXd::Zero(nx + k, k + nu);
  a.B2.topRightCorner(nx, nu) = p.B2;
  a.B2.bottomLeftCorner(k, k).setIdentity();
  a.C1 = Eigen::MatrixXd::Zero(nz, nx + k);
  a.C1.leftCols(nx) = p.C1;
  a.D11 = p.D11;
  a.D12 = Eigen::MatrixXd::Zero(nz, k + nu);
  a.D12.rightCols(nu) = p.D12;
  a.C2 = Eigen::MatrixXd::Zero(k + ny, nx + k);
  a.C2.topRightCorner(k, k).setIdentity();
  a.C2.bottomLeftCorner(ny, nx) = p.C2;
  a.D21 = Eigen::MatrixXd::Zero(k + ny, nw);
  a.D21.bottomRows(ny) = p.D21;
  return a;
}

std::vector<double> SofFrequencyGrid(const LftPlant& plant, int grid_points) {
  const Eigen::VectorXcd poles = lti::Poles(plant.A);
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    const double m = std::abs(poles[i]);
    if (m > 0.0 && std::isfinite(m)) {
      lo = std::min(lo, m);
      hi = std::max(hi, m);
    }
  }
  // |p| of at most kMaxGridPoles representative poles (every pole of a plant with at most
  // that many in the upper half-plane; a conjugate has the same |p|).
  std::vector<double> mags;
  for (const auto& p : lti::RepresentativePoles(
           std::vector<std::complex<double>>(poles.data(), poles.data() + poles.size()),
           kMaxGridPoles)) {
    const double m = std::abs(p);
    if (m > 0.0 && std::isfinite(m)) mags.push_back(m);
  }
  if (!(hi > 0.0)) lo = hi = 1.0;
  std::vector<double> grid{0.0};
  if (grid_points > 0) {
    const std::vector<double> w = lti::LogSpace(0.01 * lo, 100.0 * hi, grid_points);
    grid.insert(grid.end(), w.begin(), w.end());
  }
  grid.insert(grid.end(), mags.begin(), mags.end());
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  return grid;
}

std::vector<Eigen::VectorXd> SofStartPoints(int n, int random_starts, double start_scale,
                                            double gain_bound, std::uint64_t seed) {
  std::vector<Eigen::VectorXd> starts{Eigen::VectorXd::Zero(n)};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int s = 0; s < random_starts; ++s) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i)
      x[i] = std::clamp(start_scale * normal(rng), -gain_bound, gain_bound);
    starts.push_back(std::move(x));
  }
  return starts;
}

std::uint64_t SofCheckpointFingerprint(const LftPlant& plant, int order) {
  const std::string version = std::string("ftcsynth sof ") + FTC_VERSION + " " + FTC_BUILD_ID;
  return goals::PlantFingerprint(AugmentForOrder(plant, order).ToGoalPlant(),
                                 goals::Fnv1a(version.data(), version.size()));
}

SofResult SolveSof(const LftPlant& original, const SofOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.random_starts < 0) throw std::invalid_argument("SolveSof: random_starts < 0");
  const LftPlant plant = AugmentForOrder(original, options.order);
  const int nu = plant.nu(), ny = plant.ny(), n = nu * ny;
  goals::GoalPlant gp = plant.ToGoalPlant();
  if (!options.checkpoint.empty()) {
    gp.memo = goals::EvaluationMemo::Open(options.checkpoint,
                                          SofCheckpointFingerprint(original, options.order));
    if (options.progress) {
      options.progress(fmt::format(
          "{}: checkpoint {}: {} evaluations recorded{}", original.name, options.checkpoint,
          gp.memo->loaded(),
          gp.memo->dropped_bytes() > 0
              ? fmt::format(" ({} bytes of a cut-short record dropped)", gp.memo->dropped_bytes())
              : std::string()));
    }
  }
  const std::vector<double> grid = SofFrequencyGrid(original, options.grid_points);

  tuner::TuningProblem problem;
  problem.num_params = n;
  problem.lower = Eigen::VectorXd::Constant(n, -options.gain_bound);
  problem.upper = Eigen::VectorXd::Constant(n, options.gain_bound);
  problem.initial = Eigen::VectorXd::Zero(n);
  problem.start_scale = Eigen::VectorXd::Zero(n);  // the tuner draws no starts of its own
  problem.min_decay = options.min_decay;
  tuner::TuningPoint point;
  goals::Requirement norm_goal;
  norm_goal.id = "hinf";
  norm_goal.description = "||T_zw||_inf";
  norm_goal.type = goals::GoalType::kGain;
  point.goals.emplace_back(norm_goal, gp, grid);
  point.gain.K0 = Eigen::MatrixXd::Zero(nu, ny);
  for (int c = 0; c < ny; ++c) {
    for (int r = 0; r < nu; ++r) point.gain.terms.push_back({c * nu + r, r, c, 1.0});
  }
  point.stability_plant = gp;
  problem.points.push_back(std::move(point));

  std::vector<Eigen::VectorXd> starts =  // restarts are appended
      SofStartPoints(n, options.random_starts, options.start_scale, options.gain_bound,
                     options.seed);
  const Eigen::VectorXcd open_poles = lti::Poles(plant.A);
  double radius = 1.0;
  for (Eigen::Index i = 0; i < open_poles.size(); ++i) {
    radius = std::max(radius, std::abs(open_poles[i]));
  }
  const double target = -options.stabilise_margin * radius;

  std::vector<tuner::TunerResult> results(starts.size());
  std::vector<int> extra_evaluations(starts.size(), 0);
  std::mutex progress_mutex;
  // Per-start state carried from cycle 0 to the later cycles.
  struct StartState {
    Eigen::VectorXd x;       // the phase-1 point
    tuner::TuningProblem p;  // its own copy (the cycles add frequencies to the grid)
    double floor_value = std::numeric_limits<double>::infinity();
    bool go_on = false;  // another cycle is due
  };
  std::vector<StartState> state(starts.size());
  tuner::TunerOptions to;
  to.random_starts = 0;
  to.seed = options.seed;
  to.threads = 1;
  to.inner = options.inner;
  to.max_refinements = options.max_refinements;
  to.guard_rounds = true;
  to.stabilise = tuner::TunerOptions::Stabilise::kOff;  // phase 1 stabilised the start
  to.pointwise_epigraph = options.pointwise_epigraph;
  to.exact_peak_from_round = options.exact_peak_from_round;
  const double bound = options.gain_bound, decay = options.min_decay;

  // Phase 1 of start s; leaves the phase-1 point in state[s].x.
  auto stabilise = [&](std::size_t s) {
    Eigen::VectorXd x = starts[s];
    const double a0 = goals::ClosedLoopSpectralAbscissa(gp, Unvec(x, nu, ny), false).value;
    if (a0 > target) {
      x = Stabilise(gp, x, nu, ny, target, options.gain_bound);
      // Retries from perturbed points where BFGS stalled above the target (e.g. at K = 0 on a
      // plant with a multiple open-loop eigenvalue on the axis, where the abscissa has no
      // descent gradient): x + sigma N(0, I), sigma = start_scale * max(1, |x|_inf), drawn
      // from a generator seeded with (seed, start), keeping the lowest abscissa.
      std::mt19937_64 retry_rng(options.seed * 1000003u + s);
      std::normal_distribution<double> retry_normal(0.0, 1.0);
      double a = goals::ClosedLoopSpectralAbscissa(gp, Unvec(x, nu, ny), false).value;
      for (int retry = 0; retry < options.stabilise_retries && a > target; ++retry) {
        const double sigma = options.start_scale * std::max(1.0, x.cwiseAbs().maxCoeff());
        Eigen::VectorXd y = x;
        for (int i = 0; i < n; ++i) y[i] += sigma * retry_normal(retry_rng);
        y = Stabilise(gp, y, nu, ny, target, options.gain_bound);
        const double ay = goals::ClosedLoopSpectralAbscissa(gp, Unvec(y, nu, ny), false).value;
        if (ay < a) {
          a = ay;
          x = y;
        }
      }
      if (options.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(fmt::format(
            "{} start {}:  stabilise: abscissa {:.4g} -> {:.4g} (target {:.4g})", original.name, s,
            a0, goals::ClosedLoopSpectralAbscissa(gp, Unvec(x, nu, ny), false).value, target));
      }
    }
    state[s].x = x;
    state[s].p = problem;
    state[s].p.initial = x;
  };

  // One cycle of start s: phase 2 (cycle 0 from the phase-1 point, later cycles from the
  // polished point with its peak frequency on the grid), then phase 3. Sets state[s].go_on.
  auto cycle_step = [&](std::size_t s, int cycle) {
    StartState& st = state[s];
    tuner::TuningProblem& p = st.p;
    const Eigen::VectorXd& x = st.x;
    st.go_on = false;
    tuner::TunerOptions ts = to;
    if (options.progress) {
      ts.progress = [&, s](const std::string& line) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(fmt::format("{} start {}:{}", original.name, s, line));
      };
    }
    const goals::Goal& goal = p.points[0].goals[0];
    // Phase 3's objective: the exact norm, +inf outside the stable set or the bounds.
    auto norm = [&](const Eigen::VectorXd& y) {
      ValueAt v{std::numeric_limits<double>::infinity(), Eigen::VectorXd::Zero(y.size())};
      if (y.cwiseAbs().maxCoeff() > bound) return v;
      const Eigen::MatrixXd K = Unvec(y, nu, ny);
      if (!(goals::ClosedLoopSpectralAbscissa(gp, K, false).value < -decay)) return v;
      const goals::GoalValue g = goal.CertifiedWithGradient(K);
      if (!std::isfinite(g.value) || g.dK.size() != y.size()) return v;
      v.value = g.value;
      v.gradient = Vec(g.dK);
      return v;
    };
    const auto t_tune = std::chrono::steady_clock::now();
    if (cycle == 0) {
      results[s] = tuner::Tune(p, ts);
    } else {
      // Back to the tuner from the polished point, its peak frequency added to the grid:
      // where BFGS stops at a kink of several equal peaks, SQP on the pointwise max sees
      // every piece.
      const goals::GoalValue peak = goal.Certified(Unvec(results[s].x, nu, ny));
      p.points[0].goals[0].AddFrequency(peak.frequency);
      p.initial = results[s].x;
      const tuner::TunerResult again = tuner::Tune(p, ts);
      for (const auto& sr : again.starts) extra_evaluations[s] += sr.evaluations;
      if (Better(again, results[s])) results[s] = again;
    }
    const auto t_polish = std::chrono::steady_clock::now();
    if (options.polish_iterations <= 0) return;
    // The polish starts from the tuner's point when it is stable, else from the phase-1
    // point (the tuner can end unstable where the grid hides a peak of a pole near the axis).
    const bool tuner_stable = results[s].certified.stable;
    const Eigen::VectorXd from = tuner_stable ? results[s].x : x;
    if (!tuner_stable && !std::isfinite(norm(from).value)) return;
    const double before =
        tuner_stable ? results[s].certified.worst_soft : std::numeric_limits<double>::infinity();
    // Target: polish_floor times the start's first finite norm. A norm still falling
    // geometrically there tends to an infimum of 0 that no gain attains (a cheap-control
    // limit); further digits cost evaluations without changing the design.
    if (!std::isfinite(st.floor_value)) st.floor_value = options.polish_floor * norm(from).value;
    const BfgsResult b =
        Bfgs(norm, from, st.floor_value, options.polish_iterations, options.polish_tolerance,
             options.polish_stall, std::max(1.0, from.cwiseAbs().maxCoeff()),
             options.polish_restarts, {options.polish_window, options.polish_window_progress});
    const tuner::CertifiedValues c = tuner::Certify(p, b.x);
    const bool better = c.stable && c.worst_soft < before;
    if (better) {
      results[s].x = b.x;
      results[s].certified = c;
    }
    extra_evaluations[s] += b.evaluations;
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(fmt::format(
          "{} start {}:  polish {}: Soft = {:.6g} -> {:.6g}{}, evaluations = {}, iterations = {} "
          "({}); seconds: tuner {:.2f}, polish {:.2f}",
          original.name, s, cycle, before, c.worst_soft, better ? "" : " (kept)", b.evaluations,
          b.iterations, b.reason, std::chrono::duration<double>(t_polish - t_tune).count(),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_polish).count()));
    }
    // Cycle again only while the polish lowered the tuner's value by more than
    // polish_cycle_gain (relative): otherwise the tuner's point is where BFGS stops too.
    if (!(c.stable && c.worst_soft < before * (1.0 - options.polish_cycle_gain))) return;
    if (results[s].certified.worst_soft <= st.floor_value) return;
    st.go_on = true;
  };

  const int count = static_cast<int>(starts.size());
  // A memo's failure inside an inner solver is caught there; it ends the run here.
  const auto memo_check = [&gp] {
    if (gp.memo) gp.memo->ThrowIfFailed();
  };
  parallel::ParallelFor(count, options.threads, [&](int s) {
    stabilise(static_cast<std::size_t>(s));
    cycle_step(static_cast<std::size_t>(s), 0);
  });
  memo_check();
  // The prune: after cycle 0 every start has its first tuned and polished value; a start
  // that is unstable or above prune_ratio times the best stable one does no further cycles
  // (the decision reads all cycle-0 results, so it is the same for any thread count).
  if (options.prune_ratio > 0.0) {
    double best_value = std::numeric_limits<double>::infinity();
    for (const auto& r : results) {
      if (r.certified.stable) best_value = std::min(best_value, r.certified.worst_soft);
    }
    for (std::size_t s = 0; s < results.size(); ++s) {
      if (!state[s].go_on || !std::isfinite(best_value)) continue;
      if (!results[s].certified.stable ||
          results[s].certified.worst_soft > options.prune_ratio * best_value) {
        state[s].go_on = false;
        if (options.progress) {
          options.progress(fmt::format("{} start {}:  pruned: Soft = {:.6g} > {} x best {:.6g}",
                                       original.name, s, results[s].certified.worst_soft,
                                       options.prune_ratio, best_value));
        }
      }
    }
  }
  parallel::ParallelFor(count, options.threads, [&](int s) {
    const std::size_t i = static_cast<std::size_t>(s);
    for (int cycle = 1; cycle <= options.polish_cycles && state[i].go_on; ++cycle) {
      cycle_step(i, cycle);
    }
  });
  memo_check();

  // Restarts from perturbed copies of the best start's point: x + restart_scale |x|_inf
  // N(0, I), restart r drawn from a generator seeded with (seed, r), each then run as a start
  // (phase 1 if it lost stability, cycles of phases 2 and 3). Independent of each other, so
  // they run in parallel and the result does not depend on the thread count.
  if (options.restarts > 0) {
    std::size_t best_so_far = 0;
    for (std::size_t s = 1; s < results.size(); ++s) {
      if (Better(results[s], results[best_so_far])) best_so_far = s;
    }
    // Only where the best value was found by one start alone: where two or more starts end
    // within restart_agreement of it, that basin is already the one that several random
    // starts find, and the restarts would cost as many starts again.
    int agreeing = 0;
    for (const auto& r : results) {
      if (r.certified.stable &&
          r.certified.worst_soft <=
              results[best_so_far].certified.worst_soft * (1.0 + options.restart_agreement)) {
        ++agreeing;
      }
    }
    if (results[best_so_far].certified.stable && agreeing < 2) {
      const Eigen::VectorXd centre = results[best_so_far].x;
      const double sigma = options.restart_scale * std::max(centre.cwiseAbs().maxCoeff(), 1e-12);
      const std::size_t first = starts.size();
      for (int r = 0; r < options.restarts; ++r) {
        std::seed_seq seq{static_cast<std::uint64_t>(options.seed), static_cast<std::uint64_t>(2),
                          static_cast<std::uint64_t>(r)};
        std::mt19937_64 restart_rng(seq);
        std::normal_distribution<double> restart_normal(0.0, 1.0);
        Eigen::VectorXd y = centre;
        for (int i = 0; i < n; ++i) {
          y[i] = std::clamp(y[i] + sigma * restart_normal(restart_rng), -options.gain_bound,
                            options.gain_bound);
        }
        starts.push_back(std::move(y));
      }
      results.resize(starts.size());
      extra_evaluations.resize(starts.size(), 0);
      state.resize(starts.size());
      parallel::ParallelFor(options.restarts, options.threads, [&](int r) {
        const std::size_t i = first + static_cast<std::size_t>(r);
        stabilise(i);
        for (int cycle = 0; cycle <= options.polish_cycles; ++cycle) {
          cycle_step(i, cycle);
          if (!state[i].go_on) break;
        }
      });
      memo_check();
    }
  }

  std::size_t best = 0;
  for (std::size_t s = 1; s < results.size(); ++s) {
    if (Better(results[s], results[best])) best = s;
  }
  SofResult out;
  out.best_start = static_cast<int>(best);
  for (const auto& r : results) {
    for (const auto& sr : r.starts) out.evaluations += sr.evaluations;
  }
  for (int e : extra_evaluations) out.evaluations += e;
  out.K = Unvec(results[best].x, nu, ny);
  out.tuner_norm = results[best].certified.worst_soft;
  const lti::HinfNormResult h = lti::HinfNorm(plant.CloseLoop(out.K));
  out.norm = h.norm;
  out.peak_frequency = h.peak_frequency;
  out.stable = h.stable;
  const int k = options.order;
  if (k == 0) {
    out.controller = lti::StateSpace::Gain(out.K);
  } else {
    out.controller = lti::StateSpace::Make(
        out.K.topLeftCorner(k, k), out.K.topRightCorner(k, ny - k),
        out.K.bottomLeftCorner(nu - k, k), out.K.bottomRightCorner(nu - k, ny - k));
  }
  if (gp.memo) {
    out.replayed = gp.memo->replayed();
    out.computed = gp.memo->computed();
    if (options.progress) {
      options.progress(fmt::format("{}: checkpoint {}: {} evaluations replayed, {} computed",
                                   original.name, options.checkpoint, out.replayed, out.computed));
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ftc::benchmark
