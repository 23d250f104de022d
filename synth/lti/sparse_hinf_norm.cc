#include "synth/lti/sparse_hinf_norm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "synth/lti/hinf_norm.h"

namespace ftc::lti {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Golden-section iterations per peak; far more than the ~45 that refine_tolerance = 1e-9
// needs from a bracket of two grid spacings, a cap for pathological options only.
constexpr int kMaxGoldenIterations = 200;
// The dense certificate's norm counts as a peak the sampling missed when the sampled value is
// below it by more than this relative amount.
constexpr double kMissedPeakRel = 1e-6;

double MaxColumnSum(const Eigen::SparseMatrix<double>& M) {
  double best = 0.0;
  for (int j = 0; j < M.outerSize(); ++j) {
    double s = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(M, j); it; ++it) s += std::abs(it.value());
    best = std::max(best, s);
  }
  return best;
}

double MaxColumnSum(const Eigen::MatrixXd& M) {
  return M.size() == 0 ? 0.0 : M.cwiseAbs().colwise().sum().maxCoeff();
}

// sigma_max(G(jw)) with the previous right vector as the Lanczos start; +infinity at a pole.
class Evaluator {
 public:
  Evaluator(SparseFrequencyResponse& fr, SparseHinfNormResult& result) : fr_(fr), result_(result) {}
  double operator()(double w) {
    ++result_.evaluations;
    try {
      SingularTriple t = fr_.MaxSingularTriple(w, start_.size() > 0 ? &start_ : nullptr);
      result_.lanczos_iterations += t.iterations;
      start_ = std::move(t.v);
      Consider(t.sigma, w);
      return t.sigma;
    } catch (const EvaluatedAtPole&) {  // jw is a pole (singular LU or capacitance)
      Consider(kInf, w);
      return kInf;
    }
  }
  void Consider(double value, double w) {
    if (value > result_.norm) {
      result_.norm = value;
      result_.peak_frequency = w;
    }
  }

 private:
  SparseFrequencyResponse& fr_;
  SparseHinfNormResult& result_;
  Eigen::VectorXcd start_;
};

}  // namespace

SparseHinfNormResult SparseHinfNorm(const SparseLowRankSystem& sys,
                                    const SparseHinfNormOptions& options) {
  if (const std::string e = sys.Validate(); !e.empty()) {
    throw std::invalid_argument("SparseHinfNorm: " + e);
  }
  if (options.points_per_decade < 1 || !(options.decades > 0.0) || options.refine_peaks < 0 ||
      !(options.refine_tolerance > 0.0)) {
    throw std::invalid_argument(
        "SparseHinfNorm: need points_per_decade >= 1, decades > 0, refine_peaks >= 0 and "
        "refine_tolerance > 0");
  }
  SparseHinfNormResult result;
  SparseFrequencyResponse fr(sys, options.response);
  Evaluator f(fr, result);

  // Step 1: w = 0, the logarithmic grid, and the w -> infinity limit sigma_max(D_cl).
  result.norm = fr.FeedthroughMaxSingularTriple().sigma;
  result.peak_frequency = kInf;
  const double a1 = MaxColumnSum(sys.A) + MaxColumnSum(sys.L) * MaxColumnSum(sys.P);
  const double log_high = std::log10(10.0 * (a1 > 0.0 ? a1 : 1.0));
  const int n = static_cast<int>(std::ceil(options.decades * options.points_per_decade));
  const double h = 1.0 / options.points_per_decade;  // grid spacing in log10 w
  std::vector<double> log_w(static_cast<std::size_t>(n) + 1), value(log_w.size());
  const double dc = f(0.0);
  for (int k = 0; k <= n; ++k) {
    log_w[static_cast<std::size_t>(k)] = log_high - (n - k) * h;
    value[static_cast<std::size_t>(k)] = f(std::pow(10.0, log_w[static_cast<std::size_t>(k)]));
  }
  // The caller's eigenvalues a + jb whose resonance, of width about |a| at w = b, is narrower
  // than the grid spacing (4 |a| < (10^h - 1) b): sampled at b (header, step 1).
  struct Resonance {
    double w, width, value;
  };
  std::vector<Resonance> resonances;
  for (const std::complex<double>& l : options.resonances) {
    const double b = std::abs(l.imag()), a = std::abs(l.real());
    if (!(b > 0.0) || !std::isfinite(b) || !(4.0 * a < (std::pow(10.0, h) - 1.0) * b)) continue;
    const double width = std::max(a, 1e-9 * b);
    bool repeat = false;
    for (const Resonance& r : resonances) repeat = repeat || std::abs(r.w - b) <= 0.5 * r.width;
    if (!repeat) resonances.push_back({b, width, f(b)});
  }

  if (std::isfinite(result.norm)) {
    // Step 2: golden section around the best local maxima of the grid (DC, below the grid's
    // first point w_high 10^-decades, is not refined).
    std::vector<int> peaks;
    for (int k = 0; k <= n; ++k) {
      const double v = value[static_cast<std::size_t>(k)];
      const double left = k > 0 ? value[static_cast<std::size_t>(k - 1)] : dc;
      const double right = k < n ? value[static_cast<std::size_t>(k + 1)] : -kInf;
      if (v >= left && v >= right) peaks.push_back(k);
    }
    std::stable_sort(peaks.begin(), peaks.end(), [&](int a, int b) {
      return value[static_cast<std::size_t>(a)] > value[static_cast<std::size_t>(b)];
    });
    if (static_cast<int>(peaks.size()) > options.refine_peaks) peaks.resize(options.refine_peaks);
    constexpr double kGolden = 0.6180339887498949;  // (sqrt(5) - 1) / 2
    // Golden section over log w in [a, b] from the peak (w0, v0); the largest value evaluated.
    auto refine = [&](double a, double b, double w0, double v0) {
      double c = b - kGolden * (b - a), d = a + kGolden * (b - a);
      double fc = f(std::pow(10.0, c)), fd = f(std::pow(10.0, d));
      SparseHinfNormResult::Peak peak{w0, v0};
      auto keep = [&](double lw, double v) {
        if (v > peak.value) peak = {std::pow(10.0, lw), v};
      };
      keep(c, fc);
      keep(d, fd);
      for (int it = 0; it < kMaxGoldenIterations && b - a > options.refine_tolerance; ++it) {
        if (fc >= fd) {  // a maximum lies in [a, d]
          b = d;
          d = c;
          fd = fc;
          c = b - kGolden * (b - a);
          fc = f(std::pow(10.0, c));
        } else {  // in [c, b]
          a = c;
          c = d;
          fc = fd;
          d = a + kGolden * (b - a);
          fd = f(std::pow(10.0, d));
        }
        keep(c, fc);
        keep(d, fd);
        if (!std::isfinite(fc) || !std::isfinite(fd)) break;
      }
      return peak;
    };
    for (int k : peaks) {
      const double lw = log_w[static_cast<std::size_t>(k)];
      result.local_peaks.push_back(
          refine(lw - h, lw + h, std::pow(10.0, lw), value[static_cast<std::size_t>(k)]));
    }
    for (const Resonance& r : resonances) {
      result.local_peaks.push_back(
          refine(std::log10(r.w - 4.0 * r.width), std::log10(r.w + 4.0 * r.width), r.w, r.value));
    }
    std::stable_sort(result.local_peaks.begin(), result.local_peaks.end(),
                     [](const auto& a, const auto& b) { return a.value > b.value; });
  }
  result.sampled_norm = result.norm;
  result.sampled_peak_frequency = result.peak_frequency;

  // Step 3: the dense certificate.
  if (options.certify_max_states > 0 && sys.nx() <= options.certify_max_states) {
    HinfNormOptions ho;
    ho.relative_tolerance = options.certify_tolerance;
    const HinfNormResult dense = HinfNorm(sys.ToDense(), ho);
    result.stability_checked = true;
    result.stable = dense.stable;
    if (!dense.stable) {
      result.norm = kInf;
      result.peak_frequency = std::numeric_limits<double>::quiet_NaN();
      result.certified = true;  // the H-infinity norm of an unstable system is +infinity
    } else {
      result.certified = dense.converged;
      result.upper_bound = (1.0 + 2.0 * options.certify_tolerance) * dense.norm;
      result.sampling_missed_peak = result.sampled_norm < dense.norm / (1.0 + kMissedPeakRel);
      if (dense.norm > result.norm && std::isfinite(dense.peak_frequency)) {
        f(dense.peak_frequency);
      }
    }
  }
  return result;
}

}  // namespace ftc::lti
