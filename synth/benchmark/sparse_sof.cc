#include "synth/benchmark/sparse_sof.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "synth/benchmark/sof.h"
#include "synth/goals/goal_plant.h"
#include "synth/goals/pole_goal.h"
#include "synth/lti/poles.h"
#include "synth/lti/sparse_frequency_response.h"
#include "synth/lti/umfpack_lu.h"
#include "synth/parallel/parallel_for.h"
#include "synth/tuner/epigraph.h"
#include "synth/tuner/inner_solver.h"
#include "synth/tuner/nonsmooth_bfgs.h"

namespace ftc::benchmark {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The epigraph step's stability row alpha(K) + kEpigraphDecay <= 0 (the tuner's min_decay).
constexpr double kEpigraphDecay = 1e-7;

using tuner::Bfgs;
using tuner::BfgsResult;
using tuner::ValueAt;

Eigen::MatrixXd Unvec(const Eigen::VectorXd& x, int rows, int cols) {
  return Eigen::Map<const Eigen::MatrixXd>(x.data(), rows, cols);
}

Eigen::VectorXd Vec(const Eigen::MatrixXd& K) {
  return Eigen::Map<const Eigen::VectorXd>(K.data(), K.size());
}

// The time limit's clock (SparseSofOptions::clock): its reading, or steady_clock's seconds.
double ClockSeconds(const SparseSofOptions& o) {
  if (o.clock) return o.clock();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One frequency of Omega: its factorisation of jwI - A (kept) and the last right singular
// vector (the next Lanczos start).
struct FrequencyPoint {
  double w = 0.0;
  std::unique_ptr<lti::SparseFrequencyResponse> fr;
  Eigen::VectorXcd v;
};

// The number of closed-loop eigenvalues in the open right half-plane by the argument
// principle (header, "stability"): det(sI - A - B2 K C2) = det(sI - A) d(s),
// d(s) = det(I - K T22(s)), T22(s) = C2 (sI - A)^{-1} B2 (ny x nu, K-independent), so
//   Z(K) = P - (change of arg d(jw) over w from 0 to infinity) / pi,
// P the open-loop count. T22(jw) is kept for every frequency sampled (a few dozen bytes each)
// and sampled anew only where the phase control below asks for it: consecutive samples must
// satisfy |d_b - d_a| <= kChord min(|d_a|, |d_b|) (the chord keeps away from the origin, and
// the increment is the principal arg(d_b / d_a)), else the interval is bisected (in log w;
// halved towards 0). Past w_end = |A|_2 + 2 |K| |C2| |B2| (Frobenius bounds),
// |K T22(jw)| <= 1/2, so each eigenvalue factor of d stays in the disc |z - 1| <= 1/2 and the
// tail's arg change is -arg d(j w_end) exactly. -1 when a sample is a pole (d = 0), the
// bisection depth runs out, or the count is not within 0.25 of an integer.
class NyquistCount {
 public:
  NyquistCount(const SparseLftPlant& plant, int open_unstable, double w_low, double w_high,
               int per_decade)
      : nu_(plant.nu()), ny_(plant.ny()), open_unstable_(open_unstable), c2_(plant.C2) {
    std::vector<Eigen::Triplet<std::complex<double>, int>> t;
    const int n = plant.nx();
    for (int j = 0; j < n; ++j) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(plant.A, j); it; ++it) {
        t.emplace_back(static_cast<int>(it.row()), j, -it.value());
      }
      t.emplace_back(j, j, 0.0);
    }
    lti::UmfpackComplexLu::SparseMatrix& pattern = pattern_;
    pattern.resize(n, n);
    pattern.setFromTriplets(t.begin(), t.end());
    pattern.makeCompressed();
    minus_a_.assign(pattern.valuePtr(), pattern.valuePtr() + pattern.nonZeros());
    for (int j = 0; j < n; ++j) {
      for (int k = pattern.outerIndexPtr()[j]; k < pattern.outerIndexPtr()[j + 1]; ++k) {
        if (pattern.innerIndexPtr()[k] == j) diagonal_.push_back(k);
      }
    }
    lu_ = std::make_unique<lti::UmfpackComplexLu>(pattern);
    const Eigen::MatrixXd b2(plant.B2), c2(plant.C2);
    b2_ = b2.cast<std::complex<double>>();
    a_norm_ = lti::SpectralRadiusBound(plant.A, b2, c2, Eigen::MatrixXd::Zero(nu_, ny_));
    bc_norm_ = b2.norm() * c2.norm();
    step_ = std::pow(10.0, 1.0 / per_decade);
    Sample(0.0);
    for (double w = w_low; w < w_high * step_; w *= step_) Sample(w);
  }

  // A copy has its own LU (its own symbolic analysis) and a copy of the samples, so copies
  // may sample concurrently.
  NyquistCount(const NyquistCount& o)
      : nu_(o.nu_),
        ny_(o.ny_),
        open_unstable_(o.open_unstable_),
        c2_(o.c2_),
        b2_(o.b2_),
        pattern_(o.pattern_),
        minus_a_(o.minus_a_),
        diagonal_(o.diagonal_),
        lu_(std::make_unique<lti::UmfpackComplexLu>(o.pattern_)),
        samples_(o.samples_),
        a_norm_(o.a_norm_),
        bc_norm_(o.bc_norm_),
        step_(o.step_) {}
  NyquistCount& operator=(const NyquistCount&) = delete;

  int Count(const Eigen::MatrixXd& K) {
    const double w_end = a_norm_ + 2.0 * K.norm() * bc_norm_;
    while (samples_.rbegin()->first < w_end) Sample(samples_.rbegin()->first * step_);
    double total = 0.0;
    auto it = samples_.begin();
    double wa = it->first;
    std::complex<double> da = D(K, it->second);
    if (std::abs(da) == 0.0) return -1;
    for (++it; it != samples_.end() && wa < w_end; ++it) {
      const double wb = it->first;
      const std::complex<double> db = D(K, it->second);
      if (!Increment(K, wa, da, wb, db, 0, total)) return -1;
      wa = wb;
      da = db;
    }
    total -= std::arg(da);  // the tail past w_end
    const double z = open_unstable_ - total / kPi;
    const double zr = std::round(z);
    if (std::abs(z - zr) > 0.25) return -1;
    return static_cast<int>(zr);
  }

  // Samples around a lightly damped eigenvalue a + jb of A (b > 0, |a| < (step - 1) b, the
  // log grid's relative spacing): T22 has a resonance of width about |a| at w = b, which the
  // log grid steps over, so that the chord test below sees neither its phase swing nor a
  // closed-loop eigenvalue near it (a stable pair at -0.05 +- 60j, made unstable by the gain,
  // counted Z = 0). Samples at b and b +- |a| 2^k while |a| 2^k < (step - 1) b: around b the
  // spacing is then about the distance to b, on which scale d is smooth and the chord test
  // holds. |a| is taken as at least 1e-6 b (at most about 40 samples per eigenvalue). The
  // number of samples added.
  int ResolveResonance(std::complex<double> lambda) {
    const double b = std::abs(lambda.imag());
    const double spacing = (step_ - 1.0) * b;
    const double a = std::max(std::abs(lambda.real()), 1e-6 * b);
    if (!(b > 0.0) || !(a < spacing)) return 0;
    const std::size_t had = samples_.size();
    Sample(b);
    for (double h = a; h < spacing; h *= 2.0) {
      Sample(b - h);
      Sample(b + h);
    }
    return static_cast<int>(samples_.size() - had);
  }

  int open_unstable() const { return open_unstable_; }
  std::size_t samples() const { return samples_.size(); }
  long factorizations() const { return factorizations_; }

 private:
  static constexpr double kPi = 3.141592653589793;
  static constexpr double kChord = 0.5;
  static constexpr int kMaxDepth = 50;

  std::complex<double> D(const Eigen::MatrixXd& K, const Eigen::MatrixXcd& t22) const {
    const Eigen::MatrixXcd M =
        Eigen::MatrixXcd::Identity(nu_, nu_) - K.cast<std::complex<double>>() * t22;
    return M.determinant();
  }

  const Eigen::MatrixXcd& Sample(double w) {
    auto found = samples_.find(w);
    if (found != samples_.end()) return found->second;
    std::vector<std::complex<double>> values = minus_a_;
    for (int k : diagonal_) values[static_cast<std::size_t>(k)] += std::complex<double>(0.0, w);
    ++factorizations_;
    Eigen::MatrixXcd t22(ny_, nu_);
    if (!lu_->Factor(values)) {
      t22.setConstant(std::complex<double>(std::numeric_limits<double>::quiet_NaN(), 0.0));
    } else {
      Eigen::MatrixXcd y(b2_.rows(), nu_);
      for (int i = 0; i < nu_; ++i) y.col(i) = lu_->Solve(b2_.col(i));
      t22 = c2_.cast<std::complex<double>>() * y;
    }
    return samples_.emplace(w, std::move(t22)).first->second;
  }

  bool Increment(const Eigen::MatrixXd& K, double wa, std::complex<double> da, double wb,
                 std::complex<double> db, int depth, double& total) {
    if (!std::isfinite(std::abs(da)) || !std::isfinite(std::abs(db)) || std::abs(db) == 0.0) {
      return false;
    }
    if (std::abs(db - da) <= kChord * std::min(std::abs(da), std::abs(db))) {
      total += std::arg(db / da);
      return true;
    }
    if (depth >= kMaxDepth) return false;
    const double wm = wa > 0.0 ? std::sqrt(wa * wb) : 0.5 * wb;
    const std::complex<double> dm = D(K, Sample(wm));
    return Increment(K, wa, da, wm, dm, depth + 1, total) &&
           Increment(K, wm, dm, wb, db, depth + 1, total);
  }

  int nu_, ny_, open_unstable_;
  Eigen::SparseMatrix<double> c2_;
  Eigen::MatrixXcd b2_;
  lti::UmfpackComplexLu::SparseMatrix pattern_;
  std::vector<std::complex<double>> minus_a_;
  std::vector<int> diagonal_;
  std::unique_ptr<lti::UmfpackComplexLu> lu_;
  std::map<double, Eigen::MatrixXcd> samples_;
  double a_norm_ = 0.0, bc_norm_ = 0.0, step_ = 10.0;
  long factorizations_ = 0;
};

// One start: phases 1 and 2 (header).
class Start {
 public:
  // Tracks the eigenvalues near sigma and near each of `shifts` (the open-loop scan's).
  Start(const SparseLftPlant& plant, const SparseSofOptions& options,
        const SparseSearchDepth& depth, double sigma,
        const std::vector<std::complex<double>>& shifts, double target, const NyquistCount& nyquist,
        int index, double deadline, std::atomic<bool>& some_start_stable,
        std::function<void(const std::string&)> progress)
      : plant_(plant),
        o_(options),
        depth_(depth),
        b2_(plant.B2),
        c2_(plant.C2),
        sigma_(sigma),
        nyquist_(nyquist),
        target_(target),
        index_(index),
        deadline_(deadline),
        some_start_stable_(some_start_stable),
        progress_(std::move(progress)),
        nu_(plant.nu()),
        ny_(plant.ny()) {
    Track(sigma);
    for (const std::complex<double>& s : shifts) Track(s);
    response_.lanczos_tolerance = options.lanczos_tolerance;
    response_.max_lanczos_iterations = options.sweep.response.max_lanczos_iterations;
    response_.dense_max_dim = options.sweep.response.dense_max_dim;
  }

  // alpha(K): the rightmost of the tracked shifts' rightmost eigenvalues (value +inf where a
  // shift is a closed-loop eigenvalue).
  lti::RightmostEigen Rightmost(const Eigen::VectorXd& x, bool with_left) const {
    lti::RightmostEigen best;
    best.value = kInf;
    bool first = true;
    for (const auto& e : tracked_) {
      try {
        lti::RightmostEigen r = e->Rightmost(Unvec(x, nu_, ny_), with_left);
        if (first || r.value.real() > best.value.real()) best = std::move(r);
      } catch (const lti::EvaluatedAtPole&) {
        best = lti::RightmostEigen();
        best.value = kInf;
        return best;
      }
      first = false;
    }
    return best;
  }

  // Abscissa and its gradient (phase 1's objective, and the epigraph step's stability row);
  // Abscissa counts one objective evaluation, AbscissaWithGradient none.
  ValueAt AbscissaWithGradient(const Eigen::VectorXd& x) const {
    const lti::RightmostEigen e = Rightmost(x, true);
    if (!std::isfinite(e.value.real())) return {kInf, Eigen::VectorXd::Zero(x.size())};
    return {e.value.real(), Vec(e.gradient)};
  }
  ValueAt Abscissa(const Eigen::VectorXd& x) {
    ++evaluations_;
    return AbscissaWithGradient(x);
  }

  double AbscissaValue(const Eigen::VectorXd& x) const { return Rightmost(x, false).value.real(); }

  // Arnoldi is blind (alpha(K) <= target, yet the argument principle counts Z > 0 or cannot
  // count): the scan of lti::ScanRightEigenvalues looks for the eigenvalues right of the
  // target that no tracked shift sees, and their shifts join the tracked ones. The number of
  // shifts added.
  int TrackMissed(const Eigen::VectorXd& x) {
    const Eigen::MatrixXd K = Unvec(x, nu_, ny_);
    const int z = nyquist_.Count(K);
    const std::vector<lti::ShiftedEigenvalue> found = lti::ScanRightEigenvalues(
        plant_.A, b2_, c2_, K, sigma_, lti::SpectralRadiusBound(plant_.A, b2_, c2_, K), target_,
        o_.eigs, o_.scan_per_decade, std::max(z, 0));
    int added = 0;
    std::string seen;
    for (const lti::ShiftedEigenvalue& f : found) {
      seen += fmt::format(" {:.6g}{:+.6g}j", f.value.real(), f.value.imag());
      bool tracked = false;
      for (const auto& e : tracked_) tracked = tracked || e->sigma() == f.shift;
      if (!tracked && static_cast<int>(tracked_.size()) < o_.max_tracked_shifts) {
        Track(f.shift);
        ++added;
      }
    }
    Progress(
        fmt::format("Arnoldi near the shifts sees alpha <= {:.4g}, the argument principle "
                    "counts Z = {}: the scan found{}; {} shift(s) added, {} tracked",
                    target_, z, found.empty() ? " nothing" : seen, added, tracked_.size()));
    return added;
  }

  // Stable by the argument principle (NyquistCount) and |K_ij| <= gain_bound.
  bool Stable(const Eigen::VectorXd& x) {
    if (!x.allFinite() || x.cwiseAbs().maxCoeff() > o_.gain_bound) return false;
    return nyquist_.Count(Unvec(x, nu_, ny_)) == 0;
  }

  // Phase 1's fallback objective (header, "phase 1"): the rightmost eigenvalue of the dense
  // A + B2 K C2 and its gradient (goals::ClosedLoopSpectralAbscissa: Re of
  // (w^H B2)^T (C2 v)^T / (w^H v) for the right and left eigenvectors v, w), which no distance
  // from a shift blinds. The dense matrices are formed at the first call (plants of at most
  // dense_stabilise_max_states states). DenseAbscissa counts one objective evaluation,
  // DenseAbscissaValue none.
  ValueAt DenseAbscissaValue(const Eigen::VectorXd& x) {
    if (!dense_) {
      dense_ = std::make_unique<goals::GoalPlant>(
          lti::StateSpace(Eigen::MatrixXd(plant_.A), b2_, c2_, Eigen::MatrixXd::Zero(ny_, nu_)), 0,
          0);
    }
    const goals::SpectralAbscissaValue a =
        goals::ClosedLoopSpectralAbscissa(*dense_, Unvec(x, nu_, ny_), true);
    return {a.value, Vec(a.dK)};
  }
  ValueAt DenseAbscissa(const Eigen::VectorXd& x) {
    ++evaluations_;
    return DenseAbscissaValue(x);
  }

  // Phase 1 from x0 (header): `run` from x0, then while the result is not stable up to
  // stabilise_retries runs from K + s N(0, I), s = start_scale max(1, |K|_inf), keeping a
  // stable result or else the lowest `value`; no retry once stop() holds. The kept K and its
  // value.
  template <class Run, class Value, class Stop>
  std::pair<Eigen::VectorXd, double> WithRetries(const Eigen::VectorXd& x0, Run run, Value value,
                                                 Stop stop) {
    Eigen::VectorXd x = run(x0);
    double a = value(x);
    std::mt19937_64 rng(o_.seed * 1000003u + static_cast<std::uint64_t>(index_));
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int retry = 0; retry < o_.stabilise_retries && !Stable(x) && !stop(); ++retry) {
      const double s = o_.start_scale * std::max(1.0, x.cwiseAbs().maxCoeff());
      Eigen::VectorXd y = x;
      for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += s * normal(rng);
      y = run(y);
      const double ay = value(y);
      if (Stable(y) || ay < a) {
        a = ay;
        x = y;
      }
    }
    return {x, a};
  }

  Eigen::VectorXd Stabilise(const Eigen::VectorXd& x0) {
    const auto t0 = std::chrono::steady_clock::now();
    const double a0 = AbscissaValue(x0);
    if (!(a0 > target_) && Stable(x0)) return x0;
    // Past the time limit, once another start has a stabilising K, this one stops (header,
    // "time"): checked before each BFGS iteration, scan and retry.
    const auto give_up = [this] { return some_start_stable_.load() && TimeUp(); };
    auto bfgs = [&](const Eigen::VectorXd& from) {
      Eigen::VectorXd y = Bfgs([&](const Eigen::VectorXd& z) { return Abscissa(z); }, from, target_,
                               o_.stabilise_iterations, 1e-6, 5, kInf, 0, {}, give_up)
                              .x;
      for (Eigen::Index i = 0; i < y.size(); ++i)
        y[i] = std::clamp(y[i], -o_.gain_bound, o_.gain_bound);
      return y;
    };
    // BFGS, then, while the tracked shifts see alpha <= target but the argument principle does
    // not count Z = 0, the scan's new shifts and BFGS again.
    auto run = [&](const Eigen::VectorXd& from) {
      Eigen::VectorXd y = bfgs(from);
      for (int scan = 0; scan < o_.max_tracked_shifts; ++scan) {
        if (give_up() || AbscissaValue(y) > target_ || Stable(y) || TrackMissed(y) == 0) break;
        y = bfgs(y);
      }
      return y;
    };
    auto [x, a] = WithRetries(
        x0, run, [&](const Eigen::VectorXd& z) { return AbscissaValue(z); }, give_up);
    bool stable = Stable(x);
    Progress(
        fmt::format("stabilise: abscissa {:.6g} -> {:.6g} (target {:.4g}), {}, {} evaluations, "
                    "{:.1f} s",
                    a0, a, target_, stable ? "stable (argument principle)" : "NOT stable",
                    evaluations_, Seconds(t0)));
    if (!stable && give_up()) {
      time_limit_reached_ = true;
      Progress(fmt::format(
          "time limit of {:.6g} s reached in phase 1, and another start is stable: it stops here",
          o_.time_limit_seconds));
      return x;
    }
    if (stable || plant_.nx() > o_.dense_stabilise_max_states) return x;
    // The tracked shifts did not lead to a stabilising K: phase 1 again from x0, on the dense
    // eigenvalues (header, "phase 1").
    const auto td = std::chrono::steady_clock::now();
    const int before = evaluations_;
    dense_phase1_ = true;
    // BFGS as the dense path's phase 1 (sof.cc): no stall test, dense_stabilise_iterations;
    // stopped by the time limit (each evaluation is an O(nx^3) eigenvalue problem).
    const auto time_up = [this] { return TimeUp(); };
    const auto dense = [&](const Eigen::VectorXd& from) {
      Eigen::VectorXd y = Bfgs([&](const Eigen::VectorXd& z) { return DenseAbscissa(z); }, from,
                               target_, o_.dense_stabilise_iterations, 0.0, 0, kInf, 0, {}, time_up)
                              .x;
      for (Eigen::Index i = 0; i < y.size(); ++i)
        y[i] = std::clamp(y[i], -o_.gain_bound, o_.gain_bound);
      return y;
    };
    const Eigen::VectorXd tracked = x;
    std::tie(x, a) = WithRetries(
        x0, dense, [&](const Eigen::VectorXd& z) { return DenseAbscissaValue(z).value; }, time_up);
    stable = Stable(x);
    // Where the fallback ends unstable too (the time limit may stop it at x0), the start keeps
    // the lower dense abscissa of the two results.
    double tracked_dense = kInf;
    if (!stable) {
      tracked_dense = DenseAbscissaValue(tracked).value;
      if (tracked_dense <= a) x = tracked;
    }
    if (TimeUp()) {
      time_limit_reached_ = true;
      Progress(fmt::format(
          "time limit of {:.6g} s reached in phase 1 on the dense eigenvalues: it stops at the "
          "lowest abscissa found",
          o_.time_limit_seconds));
    }
    Progress(fmt::format(
        "the tracked shifts did not stabilise: phase 1 again on the dense "
        "eigenvalues ({} states): abscissa {:.6g} -> {:.6g} (target {:.4g}), {}, {} "
        "evaluations, {:.1f} s{}",
        plant_.nx(), DenseAbscissaValue(x0).value, a, target_,
        stable ? "stable (argument principle)" : "NOT stable", evaluations_ - before, Seconds(td),
        !stable && tracked_dense <= a
            ? fmt::format("; kept the tracked result (dense abscissa {:.6g})", tracked_dense)
            : ""));
    return x;
  }

  // f(K) on Omega and its gradient (phase 2's objective).
  ValueAt Norm(const Eigen::VectorXd& x) {
    ++evaluations_;
    ValueAt out{kInf, Eigen::VectorXd::Zero(x.size())};
    if (!Stable(x)) return out;
    double best = -kInf;
    const bool sampled = SampleOmega(x, [&](const FrequencyPoint& p, const lti::SingularTriple& t) {
      if (t.sigma > best) {
        best = t.sigma;
        out.value = t.sigma;
        out.gradient = Vec(plant_.SigmaGradient(*p.fr, t.u, t.v));
      }
      return true;
    });
    // Some w_k is a closed-loop pole: sigma_max is unbounded there (the argument principle
    // missed an eigenvalue on the axis), so f is +inf, as at an unstable point.
    if (!sampled) return ValueAt{kInf, Eigen::VectorXd::Zero(x.size())};
    return out;
  }

  // sigma_max(T_zw(K, j w_k)) with its singular vectors at every w_k of Omega in turn,
  // K = Unvec(x): the rank-nu update of K on the kept LU, Lanczos warm-started from (and then
  // keeping) the frequency's last right singular vector; visit(point, triple) returns false to
  // stop. False where some w_k is a closed-loop pole (the frequencies after it not sampled).
  template <class Visit>
  bool SampleOmega(const Eigen::VectorXd& x, Visit visit) {
    const Eigen::MatrixXd K = Unvec(x, nu_, ny_);
    const Eigen::MatrixXd P = K * Eigen::MatrixXd(plant_.C2), Q = K * Eigen::MatrixXd(plant_.D21);
    for (FrequencyPoint& p : points_) {
      try {
        p.fr->SetUpdate(P, Q);
      } catch (const lti::EvaluatedAtPole&) {  // jw is a closed-loop pole
        return false;
      }
      const lti::SingularTriple t =
          p.fr->FactoredMaxSingularTriple(p.v.size() > 0 ? &p.v : nullptr);
      p.v = t.v;
      if (!visit(static_cast<const FrequencyPoint&>(p), t)) break;
    }
    return true;
  }

  // Phase 2's epigraph rows at z = [x; t] (header): sigma_max(T_zw(K, j w_k)) / scale - t for
  // every w_k of Omega, then alpha(K) + kEpigraphDecay (s = 1 rad/s), with their Jacobian;
  // max_abscissa is alpha(K) itself (as in tuner::Epigraph). An x that is not stable (argument
  // principle, gain bound), where some w_k is a closed-loop pole or where some sigma_max is
  // not finite and below the cap gets the capped value tuner::kValueCap in every sigma row with
  // a zero gradient in x, and max_abscissa >= 1: the solver's merit order (smaller violation
  // first) ranks it below every stable point. One objective evaluation.
  tuner::EpigraphEvaluation OmegaRows(const Eigen::VectorXd& z, double scale) {
    ++evaluations_;
    const Eigen::Index n = z.size() - 1;
    const Eigen::VectorXd x = z.head(n);
    const double t = z[n];
    const int m = static_cast<int>(points_.size());
    tuner::EpigraphEvaluation e;
    e.c.resize(m + 1);
    e.jacobian = Eigen::MatrixXd::Zero(m + 1, n + 1);
    e.jacobian.col(n).head(m).setConstant(-1.0);
    const ValueAt a = AbscissaWithGradient(x);
    e.c[m] = std::isfinite(a.value) ? a.value + kEpigraphDecay : 1.0;
    e.jacobian.row(m).head(n) = a.gradient.transpose();
    e.max_abscissa = std::isfinite(a.value) ? a.value : 1.0;
    bool ok = Stable(x);
    if (ok) {
      e.worst_soft = -kInf;
      int k = 0;
      bool capped = false;
      ok = SampleOmega(x, [&](const FrequencyPoint& p, const lti::SingularTriple& tr) {
        if (!(tr.sigma / scale < tuner::kValueCap)) {  // NaN, or at the cap
          capped = true;
          return false;
        }
        e.c[k] = tr.sigma / scale - t;
        e.jacobian.row(k).head(n) =
            Vec(plant_.SigmaGradient(*p.fr, tr.u, tr.v)).transpose() / scale;
        e.worst_soft = std::max(e.worst_soft, tr.sigma / scale);
        ++k;
        return true;
      });
      ok = ok && !capped;
    }
    if (!ok) {
      e.c.head(m).setConstant(tuner::kValueCap - t);
      e.jacobian.topLeftCorner(m, n).setZero();
      e.worst_soft = tuner::kValueCap;
      e.max_abscissa = std::max(e.max_abscissa, 1.0);
    }
    return e;
  }

  // The epigraph step from y with f(y) = fy on Omega (header, phase 2): the depth's epigraph
  // solver (SLSQP by default) on the rows of OmegaRows, values in units of fy; its best point
  // when f on Omega there (one more evaluation) is below fy, else y.
  struct StepResult {
    Eigen::VectorXd x;
    double value = kInf;  // f on Omega at x
    int evaluations = 0;  // the solver's (a repeated request at one point counts again)
    std::string status = "off";
  };
  StepResult EpigraphStep(const Eigen::VectorXd& y, double fy) {
    StepResult out{y, fy};
    if (depth_.epigraph.max_evaluations <= 0 || !(fy > 0.0) || !std::isfinite(fy)) return out;
    struct Rows : tuner::EpigraphProblem {
      Start* start;
      double scale;
      int n, m;
      int num_params() const override { return n; }
      int num_constraints() const override { return m; }
      tuner::EpigraphEvaluation Evaluate(const Eigen::VectorXd& z, bool) const override {
        return start->OmegaRows(z, scale);
      }
    } rows;
    rows.start = this;
    rows.scale = fy;
    rows.n = static_cast<int>(y.size());
    rows.m = static_cast<int>(points_.size()) + 1;
    Eigen::VectorXd z0(y.size() + 1);
    z0 << y, 1.0;
    const Eigen::VectorXd bound = Eigen::VectorXd::Constant(y.size(), o_.gain_bound);
    const tuner::InnerResult r = tuner::SolveInner(rows, z0, -bound, bound, depth_.epigraph);
    out.evaluations = r.evaluations;
    out.status = r.status;
    const Eigen::VectorXd x = r.z.head(y.size());
    const double fx = Norm(x).value;
    if (fx < fy) {
      out.x = x;
      out.value = fx;
    }
    return out;
  }

  // Adds w to Omega (factored once) unless it is there already.
  void AddFrequency(double w) {
    if (!std::isfinite(w) || w < 0.0) return;
    for (const FrequencyPoint& p : points_) {
      if (std::abs(p.w - w) <= 1e-9 * std::max(1.0, w)) return;
    }
    FrequencyPoint p;
    p.w = w;
    p.fr = std::make_unique<lti::SparseFrequencyResponse>(
        plant_.CloseLoop(Eigen::MatrixXd::Zero(nu_, ny_)), response_);
    p.fr->Factor(w);  // throws only at a pole of A on the axis (none for a sweep's peak)
    ++factorizations_;
    points_.push_back(std::move(p));
  }

  lti::SparseHinfNormResult Sweep(const Eigen::VectorXd& x) {
    lti::SparseHinfNormResult r =
        lti::SparseHinfNorm(plant_.CloseLoop(Unvec(x, nu_, ny_)), o_.sweep);
    factorizations_ += r.evaluations;
    return r;
  }

  // Adds the sweep's peaks (its global peak and refined local maxima above half of it) to
  // Omega, up to max_frequencies; the number added.
  int AddPeaks(const lti::SparseHinfNormResult& s) {
    const std::size_t had = points_.size();
    auto add = [&](double w) {
      if (static_cast<int>(points_.size()) < depth_.max_frequencies) AddFrequency(w);
    };
    add(s.peak_frequency);
    for (const auto& p : s.local_peaks) {
      if (p.value >= 0.5 * s.norm) add(p.frequency);
    }
    return static_cast<int>(points_.size() - had);
  }

  // One pass of phase 2's rounds (header) from x with sweep value v: each round starts from
  // the pass's lowest sweep so far; x_ and value_ keep the lowest of all passes.
  void Rounds(const Eigen::VectorXd& x, double v, int pass) {
    Eigen::VectorXd from = x;
    double pass_value = v;
    const std::string name = pass == 0 ? "round" : fmt::format("pass {} round", pass + 1);
    const auto time_up = [this] { return TimeUp(); };
    for (int round = 0; round <= depth_.outer_rounds; ++round) {
      if (TimeUp()) {
        TimeLimitReached(fmt::format("before {} {}", name, round));
        break;
      }
      const auto tr = std::chrono::steady_clock::now();
      const double before = Norm(from).value;
      const BfgsResult b = Bfgs([&](const Eigen::VectorXd& z) { return Norm(z); }, from, -kInf,
                                o_.bfgs_iterations, o_.bfgs_tolerance, o_.bfgs_stall,
                                std::max(1.0, from.cwiseAbs().maxCoeff()), 1, {}, time_up);
      const double fb = std::min(before, b.value);
      // Past the time limit the round skips its epigraph step; its sweep still decides whether
      // the point is kept.
      const bool late = TimeUp();
      const Eigen::VectorXd& bfgs_point = b.value <= before ? b.x : from;
      const StepResult step = late ? StepResult{bfgs_point, fb, 0, "skipped: time limit"}
                                   : EpigraphStep(bfgs_point, fb);
      const Eigen::VectorXd& y = step.x;
      if (late && y == from) {  // the round did not move: from's sweep is pass_value
        TimeLimitReached(fmt::format("in {} {}", name, round));
        break;
      }
      const lti::SparseHinfNormResult s = Sweep(y);
      const bool better = s.norm < pass_value;
      const std::string epigraph = depth_.epigraph.max_evaluations > 0
                                       ? fmt::format(", epigraph -> {:.8g} ({} evaluations, {})",
                                                     step.value, step.evaluations, step.status)
                                       : "";
      Progress(fmt::format(
          "{} {}: max over {} frequencies {:.8g} -> {:.8g} ({} evaluations, {} iterations, "
          "{}){}; sweep {:.8g} at w = {:.6g}{}; {:.1f} s",
          name, round, points_.size(), before, fb, b.evaluations, b.iterations, b.reason, epigraph,
          s.norm, s.peak_frequency,
          !better           ? " (not kept)"
          : s.norm < value_ ? ""
                            : " (kept in this pass; an earlier pass's is lower)",
          Seconds(tr)));
      if (better) {
        from = y;
        pass_value = s.norm;
      }
      if (s.norm < value_) {
        x_ = y;
        value_ = s.norm;
      }
      if (late) {
        TimeLimitReached(fmt::format("in {} {}", name, round));
        break;
      }
      // Omega agrees with the sweep at y: converged.
      if (!(s.norm > step.value * (1.0 + o_.sweep_gain))) break;
      if (AddPeaks(s) == 0) break;  // nothing new to add (or Omega full)
    }
  }

  // Phases 1 and 2 from x0.
  void Run(const Eigen::VectorXd& x0) {
    const auto t0 = std::chrono::steady_clock::now();
    x_ = Stabilise(x0);
    if (!Stable(x_)) {
      Progress("not stabilised: no phase 2");
      return;
    }
    AddFrequency(0.0);
    lti::SparseHinfNormResult s = Sweep(x_);
    // Past the limit, the other starts' tracked phase 1 stops from now on (header, "time").
    if (std::isfinite(s.norm)) some_start_stable_ = true;
    value_ = s.norm;  // the best sweep so far, at x_
    AddPeaks(s);
    // Each pass runs its rounds from the phase-1 gain: the second on the Omega that the first
    // has grown (header, "passes").
    const Eigen::VectorXd x1 = x_;
    const double v1 = value_;
    for (int pass = 0; pass < depth_.passes && !time_limit_reached_; ++pass) {
      Rounds(x1, v1, pass);
    }
    stable_ = std::isfinite(value_) && Stable(x_);
    Progress(fmt::format("done: {:.8g}, {} frequencies, {} argument-principle samples, {:.1f} s",
                         value_, points_.size(), nyquist_.samples(), Seconds(t0)));
  }

  const Eigen::VectorXd& x() const { return x_; }
  // alpha(K)'s eigenvalue at the kept K: by the tracked shifts, or the dense rightmost
  // eigenvalue where phase 1 fell back on the dense eigenvalues (the tracked shifts may not see
  // it): the last of lti::Poles' order (ascending real part, then imaginary part).
  std::complex<double> abscissa_eigenvalue() const {
    if (!dense_phase1_) return Rightmost(x_, false).value;
    const Eigen::VectorXcd p = lti::Poles(dense_->P.A + b2_ * Unvec(x_, nu_, ny_) * c2_);
    return p[p.size() - 1];
  }
  double value() const { return value_; }
  bool stable() const { return stable_; }
  bool time_limit_reached() const { return time_limit_reached_; }
  int evaluations() const { return evaluations_; }
  long factorizations() const { return factorizations_ + nyquist_.factorizations(); }

 private:
  void Progress(const std::string& line) const {
    if (progress_) progress_(fmt::format("{} start {}: {}", plant_.name, index_, line));
  }

  bool TimeUp() const { return ClockSeconds(o_) >= deadline_; }

  void TimeLimitReached(const std::string& where) {
    time_limit_reached_ = true;
    Progress(
        fmt::format("time limit of {:.6g} s reached {}: phase 2 stops, the kept K is the "
                    "lowest sweep's",
                    o_.time_limit_seconds, where));
  }

  void Track(std::complex<double> shift) {
    tracked_.push_back(
        std::make_unique<lti::SparseLowRankEigs>(plant_.A, b2_, c2_, shift, o_.eigs));
  }

  const SparseLftPlant& plant_;
  const SparseSofOptions& o_;
  const SparseSearchDepth& depth_;
  const Eigen::MatrixXd b2_, c2_;
  const double sigma_;
  std::vector<std::unique_ptr<lti::SparseLowRankEigs>> tracked_;  // the real shift sigma first
  // Phase 1's fallback (DenseAbscissa): A, B2, C2 as dense matrices, formed at its first call;
  // dense_phase1_: the fallback ran.
  std::unique_ptr<goals::GoalPlant> dense_;
  bool dense_phase1_ = false;
  NyquistCount nyquist_;
  double target_;
  int index_;
  double deadline_;  // on ClockSeconds' clock; +inf: no limit
  // Set by every start whose phase 1 ends stable with a finite first sweep: past the limit,
  // the tracked phase 1 of the others stops.
  std::atomic<bool>& some_start_stable_;
  std::function<void(const std::string&)> progress_;
  int nu_, ny_;
  lti::SparseResponseOptions response_;
  std::vector<FrequencyPoint> points_;
  Eigen::VectorXd x_;
  double value_ = kInf;
  bool stable_ = false;
  bool time_limit_reached_ = false;
  int evaluations_ = 0;
  long factorizations_ = 0;
};

}  // namespace

SparseSofResult SolveSparseSof(const SparseLftPlant& plant, const SparseSofOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(options.time_limit_seconds > 0.0)) {
    throw std::invalid_argument("SolveSparseSof: time_limit_seconds must be > 0 (inf: no limit)");
  }
  const double deadline = ClockSeconds(options) + options.time_limit_seconds;  // inf: none
  const int nu = plant.nu(), ny = plant.ny(), n = nu * ny;
  SparseSofResult out;
  std::mutex progress_mutex;
  auto progress = [&](const std::string& line) {
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    options.progress(line);
  };

  // a0, the open-loop abscissa: the rightmost of the eigenvalues of A nearest 0 and of those in
  // the closed right half-plane that the scan of lti::ScanRightEigenvalues finds (shifts along
  // the imaginary and the positive real axis); P, the open-loop count in the open right
  // half-plane, the scan's. The shift sigma lies right of a0.
  const auto tn = std::chrono::steady_clock::now();
  const Eigen::MatrixXd b2(plant.B2), c2(plant.C2), zero = Eigen::MatrixXd::Zero(nu, ny);
  double smallest = kInf;
  // Every eigenvalue of A that Arnoldi saw (near 0 and in the scan), for the argument
  // principle's samples around lightly damped ones (NyquistCount::ResolveResonance).
  std::vector<std::complex<double>> seen;
  {
    const lti::SparseLowRankEigs open(plant.A, b2, c2, 0.0, options.eigs);
    const lti::RightmostEigen e = open.Rightmost(zero, false);
    out.open_loop_abscissa = e.value.real();
    for (const auto& l : e.nearest) smallest = std::min(smallest, std::abs(l));
    seen = e.nearest;
  }
  std::vector<std::complex<double>> open_shifts;  // the scan's shifts off the real shift
  for (const lti::ShiftedEigenvalue& f : lti::ScanRightEigenvalues(
           plant.A, b2, c2, zero, 0.0, lti::SpectralRadiusBound(plant.A, b2, c2, zero), -kInf,
           options.eigs, options.scan_per_decade)) {
    seen.push_back(f.value);
    if (f.value.real() > 0.0) {
      out.open_loop_abscissa = std::max(out.open_loop_abscissa, f.value.real());
      out.open_loop_unstable += f.value.imag() != 0.0 ? 2 : 1;
      // Each shift once (one shift may see several eigenvalues), the real shift sigma besides.
      if (f.shift.imag() != 0.0 &&
          std::find(open_shifts.begin(), open_shifts.end(), f.shift) == open_shifts.end() &&
          static_cast<int>(open_shifts.size()) + 1 < options.max_tracked_shifts) {
        open_shifts.push_back(f.shift);
      }
    }
  }
  const double a0 = out.open_loop_abscissa;
  out.shift = std::max(a0, 0.0) + std::max(1.0, std::abs(a0));
  const double target = -options.stabilise_margin * std::max(1.0, std::abs(a0));
  double a1 = 0.0;
  for (int j = 0; j < plant.A.outerSize(); ++j) {
    double c = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(plant.A, j); it; ++it)
      c += std::abs(it.value());
    a1 = std::max(a1, c);
  }
  const bool deep = plant.nx() <= options.deep_max_states;
  const SparseSearchDepth& depth = deep ? options.deep : options.shallow;
  const int random_starts =
      options.random_starts >= 0 ? options.random_starts : depth.random_starts;
  if (random_starts < 0) throw std::invalid_argument("SolveSparseSof: random_starts < 0");
  NyquistCount nyquist(plant, out.open_loop_unstable,
                       1e-3 * std::max(std::min(smallest, 1.0), 1e-12), 10.0 * std::max(a1, 1.0),
                       options.nyquist_points_per_decade);
  int resonances = 0;
  for (const std::complex<double>& l : seen) resonances += nyquist.ResolveResonance(l) > 0;
  out.factorizations += nyquist.factorizations();
  progress(fmt::format(
      "{}: {} states, {} nonzeros; open loop: abscissa {:.6g}, {} eigenvalue(s) "
      "in the right half-plane; shift {:.6g}{}; {} argument-principle samples{}, "
      "{:.1f} s; {} search: {} starts, up to {} rounds, {} frequencies{}",
      plant.name, plant.nx(), plant.nonzeros(), a0, out.open_loop_unstable, out.shift,
      open_shifts.empty() ? "" : fmt::format(" and {} off the real axis", open_shifts.size()),
      nyquist.samples(),
      resonances == 0 ? ""
                      : fmt::format(" (around {} lightly damped eigenvalue(s) of A)", resonances),
      Seconds(tn), deep ? "deep" : "shallow", random_starts + 1, depth.outer_rounds + 1,
      depth.max_frequencies, depth.epigraph.max_evaluations > 0 ? ", epigraph step" : ""));

  const std::vector<Eigen::VectorXd> starts =
      SofStartPoints(n, random_starts, options.start_scale, options.gain_bound, options.seed);
  struct Outcome {
    Eigen::VectorXd x;
    std::complex<double> abscissa;
    double value = kInf;
    bool stable = false;
    bool time_limit_reached = false;
    int evaluations = 0;
    long factorizations = 0;
  };
  std::vector<Outcome> outcomes(starts.size());
  std::atomic<bool> some_start_stable{false};
  parallel::ParallelFor(static_cast<int>(starts.size()), options.threads, [&](int s) {
    Start st(plant, options, depth, out.shift, open_shifts, target, nyquist, s, deadline,
             some_start_stable, progress);
    st.Run(starts[static_cast<std::size_t>(s)]);
    Outcome& o = outcomes[static_cast<std::size_t>(s)];
    o.x = st.x();
    o.abscissa = st.abscissa_eigenvalue();
    o.value = st.value();
    o.stable = st.stable();
    o.time_limit_reached = st.time_limit_reached();
    o.evaluations = st.evaluations();
    o.factorizations = st.factorizations();
  });
  std::size_t best = 0;
  for (std::size_t s = 0; s < outcomes.size(); ++s) {
    out.evaluations += outcomes[s].evaluations;
    out.factorizations += outcomes[s].factorizations;
    out.time_limit_reached = out.time_limit_reached || outcomes[s].time_limit_reached;
    const Outcome& a = outcomes[s];
    const Outcome& b = outcomes[best];
    if ((a.stable && !b.stable) || (a.stable == b.stable && a.value < b.value)) best = s;
  }
  out.best_start = static_cast<int>(best);
  out.objective = outcomes[best].value;
  out.K = Unvec(outcomes[best].x, nu, ny);
  out.abscissa_eigenvalue = outcomes[best].abscissa;
  {
    NyquistCount check(nyquist);
    out.closed_loop_unstable = check.Count(out.K);
  }
  // The final norm also samples the closed loop's lightly damped eigenvalues that the scan of
  // lti::ScanRightEigenvalues at K sees (header, "result").
  const auto tf = std::chrono::steady_clock::now();
  lti::SparseHinfNormOptions final_norm = options.final_norm;
  for (const lti::ShiftedEigenvalue& f : lti::ScanRightEigenvalues(
           plant.A, b2, c2, out.K, 0.0, lti::SpectralRadiusBound(plant.A, b2, c2, out.K), -kInf,
           options.eigs, options.scan_per_decade, 0, false)) {
    final_norm.resonances.push_back(f.value);
  }
  out.hinf = lti::SparseHinfNorm(plant.CloseLoop(out.K), final_norm);
  out.factorizations += out.hinf.evaluations;
  out.certified = out.hinf.certified;
  out.stable = out.hinf.stability_checked ? out.hinf.stable : out.closed_loop_unstable == 0;
  out.norm = out.stable ? out.hinf.norm : kInf;
  out.peak_frequency = out.hinf.peak_frequency;
  progress(fmt::format(
      "{}: best start {}, norm {:.8g} at w = {:.6g} ({}), {:.1f} s", plant.name, best, out.norm,
      out.peak_frequency,
      out.certified ? "certified by the dense Hamiltonian" : "sampled lower bound, attained",
      Seconds(tf)));
  out.seconds = Seconds(t0);
  return out;
}

}  // namespace ftc::benchmark
