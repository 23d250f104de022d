#include "synth/lti/step_response.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "synth/lti/poles.h"

namespace ftc::lti {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Pade [m/m] approximant r_m(M) = (V - U)^{-1} (V + U) with U the odd and V the even part of
// the numerator p_m(M) = sum_i b_i M^i (Higham 2005, eq. (2.2) and the coefficients b_i of
// Algorithm 2.3), for m in {3, 5, 7, 9}.
Eigen::MatrixXd PadeLowDegree(const Eigen::MatrixXd& M, int m) {
  static constexpr double b3[] = {120.0, 60.0, 12.0, 1.0};
  static constexpr double b5[] = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
  static constexpr double b7[] = {17297280.0, 8648640.0, 1995840.0, 277200.0,
                                  25200.0,    1512.0,    56.0,      1.0};
  static constexpr double b9[] = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0,
                                  30270240.0,    2162160.0,    110880.0,     3960.0,
                                  90.0,          1.0};
  const double* b = m == 3 ? b3 : m == 5 ? b5 : m == 7 ? b7 : b9;
  const auto n = M.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd M2 = M * M;
  // Even powers I, M^2, M^4, ... accumulated: U = M sum_k b_{2k+1} M^{2k}, V = sum_k b_{2k} M^{2k}.
  Eigen::MatrixXd P = I;
  Eigen::MatrixXd Uo = b[1] * I;
  Eigen::MatrixXd V = b[0] * I;
  for (int k = 1; 2 * k <= m; ++k) {
    P = P * M2;
    V += b[2 * k] * P;
    if (2 * k + 1 <= m) Uo += b[2 * k + 1] * P;
  }
  const Eigen::MatrixXd U = M * Uo;
  return (V - U).partialPivLu().solve(V + U);
}

// Pade [13/13] with the evaluation scheme of Higham 2005, eq. (2.5)-(2.6):
//   U = M [ M6 (b13 M6 + b11 M4 + b9 M2) + b7 M6 + b5 M4 + b3 M2 + b1 I ],
//   V =     M6 (b12 M6 + b10 M4 + b8 M2) + b6 M6 + b4 M4 + b2 M2 + b0 I.
Eigen::MatrixXd Pade13(const Eigen::MatrixXd& M) {
  static constexpr double b[] = {64764752532480000.0,
                                 32382376266240000.0,
                                 7771770303897600.0,
                                 1187353796428800.0,
                                 129060195264000.0,
                                 10559470521600.0,
                                 670442572800.0,
                                 33522128640.0,
                                 1323241920.0,
                                 40840800.0,
                                 960960.0,
                                 16380.0,
                                 182.0,
                                 1.0};
  const auto n = M.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd M2 = M * M;
  const Eigen::MatrixXd M4 = M2 * M2;
  const Eigen::MatrixXd M6 = M4 * M2;
  const Eigen::MatrixXd U = M * (M6 * (b[13] * M6 + b[11] * M4 + b[9] * M2) + b[7] * M6 +
                                 b[5] * M4 + b[3] * M2 + b[1] * I);
  const Eigen::MatrixXd V =
      M6 * (b[12] * M6 + b[10] * M4 + b[8] * M2) + b[6] * M6 + b[4] * M4 + b[2] * M2 + b[0] * I;
  return (V - U).partialPivLu().solve(V + U);
}

void CheckSystem(const StateSpace& sys, const char* who) {
  if (const std::string problem = sys.Validate(); !problem.empty()) {
    throw std::invalid_argument(std::string(who) + ": " + problem);
  }
}

// Eigenvalues of A (empty for nx = 0).
Eigen::VectorXcd SystemPoles(const StateSpace& sys) {
  if (sys.nx() == 0) return Eigen::VectorXcd(0);
  return Poles(sys.A);
}

// Exact DC gain D - C A^{-1} B of a system whose A is invertible (here: stable).
double DcGainSiso(const StateSpace& sys) {
  if (sys.nx() == 0) return sys.D(0, 0);
  const Eigen::MatrixXd X = sys.A.partialPivLu().solve(sys.B);
  return sys.D(0, 0) - (sys.C * X)(0, 0);
}

// The recursion of Step; with dydt, also the exact output derivatives
// dy/dt(t_k) = C (A x_k + B u) (the right derivative at t = 0).
StepResponse StepImpl(const StateSpace& sys, double t_final, int n_points,
                      std::vector<Eigen::MatrixXd>* dydt) {
  CheckSystem(sys, "Step");
  if (!(t_final > 0.0) || !std::isfinite(t_final)) {
    throw std::invalid_argument("Step: t_final must be positive and finite, got " +
                                std::to_string(t_final));
  }
  if (n_points < 2) {
    throw std::invalid_argument("Step: n_points must be at least 2, got " +
                                std::to_string(n_points));
  }
  const int nx = sys.nx();
  const int nu = sys.nu();
  const double h = t_final / (n_points - 1);

  // Van Loan: expm([A B; 0 0] h) = [e^{Ah}, int_0^h e^{As} ds B; 0, I].
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nx + nu, nx + nu);
  M.topLeftCorner(nx, nx) = sys.A * h;
  M.topRightCorner(nx, nu) = sys.B * h;
  const Eigen::MatrixXd E = MatrixExponential(M);
  const Eigen::MatrixXd Ad = E.topLeftCorner(nx, nx);
  const Eigen::MatrixXd Bd = E.topRightCorner(nx, nu);

  StepResponse r;
  r.t.resize(n_points);
  r.y.resize(n_points);
  if (dydt != nullptr) dydt->resize(n_points);
  // Column j of X is the state for a unit step on input j: X_{k+1} = Ad X_k + Bd (u = I).
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(nx, nu);
  for (int k = 0; k < n_points; ++k) {
    r.t[k] = k * h;
    r.y[k] = sys.C * X + sys.D;                                     // y_k = C x_k + D u
    if (dydt != nullptr) (*dydt)[k] = sys.C * (sys.A * X + sys.B);  // C dx/dt
    X = Ad * X + Bd;
  }
  r.t[n_points - 1] = t_final;
  return r;
}

// Samples of a scalar signal, optionally with its exact derivatives, and the interpolant used
// between samples: the cubic Hermite interpolant when derivatives are known (error at most
// h^4 max|y^(4)| / 384), else the straight line.
class Samples {
 public:
  Samples(const std::vector<double>& t, std::vector<double> v, std::vector<double> dv)
      : t_(t), v_(std::move(v)), dv_(std::move(dv)) {}

  std::size_t size() const { return v_.size(); }
  double t(std::size_t k) const { return t_[k]; }
  double v(std::size_t k) const { return v_[k]; }

  // Interpolant on segment k = [t_k, t_{k+1}] at t_k + s h, s in [0, 1].
  double At(std::size_t k, double s) const {
    const auto a = Coefficients(k);
    return a[0] + s * (a[1] + s * (a[2] + s * a[3]));
  }

  // Where the interpolant meets level on segment k, given v_k < level <= v_{k+1} or
  // v_k > level >= v_{k+1}: bisection on p(s) - level (64 halvings: to the last bit).
  double Crossing(std::size_t k, double level) const {
    double lo = 0.0, hi = 1.0;
    const bool lo_below = v_[k] < level;
    for (int it = 0; it < 64; ++it) {
      const double mid = 0.5 * (lo + hi);
      if ((At(k, mid) < level) == lo_below) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return t_[k] + 0.5 * (lo + hi) * (t_[k + 1] - t_[k]);
  }

  // The largest |v| near sample k, refined between samples, as {value, time}: with
  // derivatives, over the stationary points of the Hermite cubics on the two neighbouring
  // segments; without, at the vertex of the parabola through v_{k-1}, v_k, v_{k+1}.
  std::pair<double, double> RefinedMaxAbs(std::size_t k) const {
    std::pair<double, double> best{std::abs(v_[k]), t_[k]};
    const std::size_t n = v_.size();
    if (!dv_.empty()) {
      if (k > 0) StationaryMax(k - 1, best);
      if (k + 1 < n) StationaryMax(k, best);
    } else if (k > 0 && k + 1 < n) {
      const double a = std::abs(v_[k - 1]), b = std::abs(v_[k]), c = std::abs(v_[k + 1]);
      const double h0 = t_[k] - t_[k - 1], h1 = t_[k + 1] - t_[k];
      // Quadratic through (-h0, a), (0, b), (h1, c): q(x) = b + p1 x + p2 x^2.
      const double p2 = ((c - b) / h1 + (a - b) / h0) / (h0 + h1);
      const double p1 = (c - b) / h1 - p2 * h1;
      if (p2 < 0.0) {
        const double x = -p1 / (2.0 * p2);
        if (x > -h0 && x < h1) best = {b + p1 * x + p2 * x * x, t_[k] + x};
      }
    }
    return best;
  }

 private:
  // Monomial coefficients of the interpolant on segment k: p(s) = a0 + a1 s + a2 s^2 + a3 s^3
  // (Hermite basis h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = -2s^3 + 3s^2,
  // h11 = s^3 - s^2 multiplied out, with slopes scaled by h).
  std::array<double, 4> Coefficients(std::size_t k) const {
    const double y0 = v_[k], y1 = v_[k + 1];
    if (dv_.empty()) return {y0, y1 - y0, 0.0, 0.0};
    const double h = t_[k + 1] - t_[k];
    const double m0 = h * dv_[k], m1 = h * dv_[k + 1];
    return {y0, m0, -3.0 * y0 - 2.0 * m0 + 3.0 * y1 - m1, 2.0 * y0 + m0 - 2.0 * y1 + m1};
  }

  // Updates best with |p| at the stationary points (p'(s) = a1 + 2 a2 s + 3 a3 s^2 = 0) of
  // the cubic on segment k that lie inside (0, 1).
  void StationaryMax(std::size_t k, std::pair<double, double>& best) const {
    auto consider = [&](double s) {
      if (!(s > 0.0 && s < 1.0)) return;
      const double value = std::abs(At(k, s));
      if (value > best.first) best = {value, t_[k] + s * (t_[k + 1] - t_[k])};
    };
    const auto a = Coefficients(k);
    const double qa = 3.0 * a[3], qb = 2.0 * a[2], qc = a[1];
    if (qa == 0.0) {
      if (qb != 0.0) consider(-qc / qb);
      return;
    }
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) return;
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));  // stable roots
    if (q != 0.0) consider(qc / q);
    consider(q / qa);
  }

  const std::vector<double>& t_;
  std::vector<double> v_;
  std::vector<double> dv_;
};

// Metrics from the samples y (and z = y / y_f, with the same interpolant).
StepMetrics MetricsFromSamples(const std::vector<double>& t, const std::vector<double>& y,
                               const std::vector<double>& dy, double final_value,
                               const StepMetricsOptions& options) {
  const std::size_t n = t.size();
  StepMetrics m{kNaN, kNaN, kNaN, kNaN, kNaN, final_value, std::abs(1.0 - final_value)};

  // Peak: the largest |y_k|, refined between samples.
  const Samples ys(t, y, dy);
  std::size_t kp = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (std::abs(y[k]) > std::abs(y[kp])) kp = k;
  }
  std::tie(m.peak, m.peak_time) = ys.RefinedMaxAbs(kp);

  if (!std::isfinite(final_value) || final_value == 0.0) return m;
  // The response normalised by y_f rises towards 1 whatever the sign of y_f.
  std::vector<double> zv(n), dz(dy.size());
  for (std::size_t k = 0; k < n; ++k) zv[k] = y[k] / final_value;
  for (std::size_t k = 0; k < dy.size(); ++k) dz[k] = dy[k] / final_value;
  const Samples z(t, std::move(zv), std::move(dz));

  // Overshoot: the largest z, refined between samples when positive (where |z| = z).
  std::size_t kz = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (z.v(k) > z.v(kz)) kz = k;
  }
  const double zmax = z.v(kz) > 0.0 ? z.RefinedMaxAbs(kz).first : z.v(kz);
  m.overshoot_percent = 100.0 * std::max(0.0, zmax - 1.0);

  // Rise time: first crossings of rise_low and rise_high (y_init = 0); a level already met
  // at t = 0 counts as reached at t = 0.
  auto first_reach = [&](double level) {
    if (z.v(0) >= level) return t[0];
    for (std::size_t k = 1; k < n; ++k) {
      if (z.v(k) >= level) return z.Crossing(k - 1, level);
    }
    return kNaN;
  };
  m.rise_time = first_reach(options.rise_high) - first_reach(options.rise_low);

  // Settling time: the last exit from the band |z - 1| <= settling_band.
  const double band = options.settling_band;
  auto outside = [&](std::size_t k) { return std::abs(z.v(k) - 1.0) > band; };
  if (outside(n - 1)) return m;  // not settled within the horizon: NaN
  std::size_t k = n - 1;
  while (k > 0 && !outside(k - 1)) --k;
  if (k == 0) {
    m.settling_time = t[0];
  } else {
    // Sample k-1 is outside on one side of the band, sample k inside: the exit is where the
    // interpolant meets that edge of the band.
    m.settling_time = z.Crossing(k - 1, z.v(k - 1) > 1.0 ? 1.0 + band : 1.0 - band);
  }
  return m;
}

}  // namespace

Eigen::MatrixXd MatrixExponential(const Eigen::MatrixXd& M) {
  if (M.rows() != M.cols()) {
    throw std::invalid_argument("MatrixExponential: matrix must be square, got " +
                                std::to_string(M.rows()) + " x " + std::to_string(M.cols()));
  }
  if (!M.allFinite()) throw std::invalid_argument("MatrixExponential: non-finite entry");
  if (M.rows() == 0) return M;
  // theta_m: largest ||M||_1 for which the [m/m] Pade approximant has backward error below
  // u = 2^-53 (Higham 2005, Table 2.3).
  static constexpr double theta3 = 1.495585217958292e-2;
  static constexpr double theta5 = 2.539398330063230e-1;
  static constexpr double theta7 = 9.504178996162932e-1;
  static constexpr double theta9 = 2.097847961257068e0;
  static constexpr double theta13 = 5.371920351148152e0;
  const double norm1 = M.cwiseAbs().colwise().sum().maxCoeff();
  if (norm1 <= theta3) return PadeLowDegree(M, 3);
  if (norm1 <= theta5) return PadeLowDegree(M, 5);
  if (norm1 <= theta7) return PadeLowDegree(M, 7);
  if (norm1 <= theta9) return PadeLowDegree(M, 9);
  // Scaling: s = max(0, ceil(log2(||M||_1 / theta13))), then r13(M / 2^s)^(2^s).
  const int s = std::max(0, static_cast<int>(std::ceil(std::log2(norm1 / theta13))));
  Eigen::MatrixXd E = Pade13(M / std::ldexp(1.0, s));
  for (int k = 0; k < s; ++k) E = E * E;
  return E;
}

StepResponse Step(const StateSpace& sys, double t_final, int n_points) {
  return StepImpl(sys, t_final, n_points, nullptr);
}

double DefaultStepHorizon(const StateSpace& sys) {
  CheckSystem(sys, "DefaultStepHorizon");
  const Eigen::VectorXcd p = SystemPoles(sys);
  double slowest_decay = kInf;  // min -Re p over stable poles
  double fastest_growth = 0.0;  // max Re p over unstable poles
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double re = p(i).real();
    if (re < 0.0) slowest_decay = std::min(slowest_decay, -re);
    if (re > 0.0) fastest_growth = std::max(fastest_growth, re);
  }
  double T = std::isfinite(slowest_decay) ? 8.0 / slowest_decay : 10.0;
  if (fastest_growth > 0.0) {
    const double cap = 10.0 / fastest_growth;
    T = std::isfinite(slowest_decay) ? std::min(T, cap) : cap;
  }
  return T;
}

StepMetrics ComputeStepMetrics(const StepResponse& response, double final_value,
                               const StepMetricsOptions& options) {
  const auto n = response.t.size();
  if (n < 2 || response.y.size() != n) {
    throw std::invalid_argument(
        "ComputeStepMetrics: need at least 2 samples with t and y of equal length");
  }
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (response.y[k].rows() < 1 || response.y[k].cols() < 1) {
      throw std::invalid_argument("ComputeStepMetrics: empty output sample");
    }
    y[k] = response.y[k](0, 0);
  }
  return MetricsFromSamples(response.t, y, {}, final_value, options);
}

StepMetrics ComputeStepMetrics(const StateSpace& siso, const StepMetricsOptions& options) {
  CheckSystem(siso, "ComputeStepMetrics");
  if (!siso.IsSiso()) {
    throw std::invalid_argument("ComputeStepMetrics: system must be SISO, got " +
                                std::to_string(siso.ny()) + " x " + std::to_string(siso.nu()));
  }
  const Eigen::VectorXcd p = SystemPoles(siso);
  bool stable = true;
  double fastest_real = 0.0;  // largest |p| over real poles
  double fastest_imag = 0.0;  // largest |Im p|
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (!(p(i).real() < 0.0)) stable = false;
    if (p(i).imag() == 0.0) fastest_real = std::max(fastest_real, std::abs(p(i)));
    fastest_imag = std::max(fastest_imag, std::abs(p(i).imag()));
  }
  if (!stable) {
    return StepMetrics{kNaN, kNaN, kNaN, kInf, kInf, kNaN, kNaN};
  }
  if (siso.nx() == 0) {
    // A static gain: the response is the constant D from t = 0.
    const double d = siso.D(0, 0);
    const StepResponse r{{0.0, 1.0}, {siso.D, siso.D}};
    StepMetrics m = ComputeStepMetrics(r, d, options);
    m.peak_time = 0.0;
    return m;
  }
  const double yf = DcGainSiso(siso);
  double T = DefaultStepHorizon(siso);
  constexpr int kMinPoints = 4001;
  constexpr int kMaxPoints = 200001;
  StepMetrics m{};
  for (int attempt = 0; attempt <= 6; ++attempt) {
    double n = kMinPoints;
    if (fastest_imag > 0.0)
      n = std::max(n, 100.0 * T * fastest_imag / (2.0 * std::numbers::pi) + 1.0);
    if (fastest_real > 0.0) n = std::max(n, 20.0 * T * fastest_real + 1.0);
    const int n_points = static_cast<int>(std::min<double>(n, kMaxPoints));
    std::vector<Eigen::MatrixXd> dydt;
    const StepResponse r = StepImpl(siso, T, n_points, &dydt);
    std::vector<double> y(r.y.size()), dy(r.y.size());
    for (std::size_t k = 0; k < y.size(); ++k) {
      y[k] = r.y[k](0, 0);
      dy[k] = dydt[k](0, 0);
    }
    m = MetricsFromSamples(r.t, y, dy, yf, options);
    // Settled within the first 80% of the horizon (or nothing to settle: y_f = 0): done.
    if (yf == 0.0 || (std::isfinite(m.settling_time) && m.settling_time <= 0.8 * T)) break;
    T *= 2.0;
  }
  return m;
}

}  // namespace ftc::lti
