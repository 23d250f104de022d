#include "synth/tuner/nonsmooth_bfgs.h"

#include <cmath>
#include <vector>

namespace ftc::tuner {

BfgsResult Bfgs(const Objective& fun, Eigen::VectorXd x, double target, int max_iterations,
                double rel_tol, int stall, double first_step, int max_restarts, BfgsWindow window,
                const std::function<bool()>& stop) {
  const int n = static_cast<int>(x.size());
  ValueAt f = fun(x);
  BfgsResult out{x, f.value, 1};
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(n, n);
  constexpr double c1 = 1e-4, c2 = 0.5;
  int stalled = 0, restarts = 0;
  bool fresh = true;            // H is the identity: scale it at the next update
  std::vector<double> history;  // f_0, f_1, ... for the progress window
  if (window.window > 0) history.push_back(f.value);
  for (int it = 0; it < max_iterations && f.value > target; ++it) {
    if (stop && stop()) {
      out.reason = "stopped";
      break;
    }
    out.iterations = it + 1;
    if (!std::isfinite(f.value) || !f.gradient.allFinite() || f.gradient.norm() == 0.0) {
      out.reason = "no gradient";
      break;
    }
    Eigen::VectorXd d = -H * f.gradient;
    double slope = f.gradient.dot(d);
    if (!(slope < 0.0)) {  // H lost positive definiteness numerically: restart
      H.setIdentity();
      d = -f.gradient;
      slope = -f.gradient.squaredNorm();
    }
    double lo = 0.0, hi = std::numeric_limits<double>::infinity(), t = 1.0;
    if (it == 0 && d.norm() > first_step) t = first_step / d.norm();
    bool accepted = false;
    Eigen::VectorXd xn;
    ValueAt fn{};
    for (int ls = 0; ls < 40; ++ls) {
      xn = x + t * d;
      fn = fun(xn);
      ++out.evaluations;
      if (!(fn.value <= f.value + c1 * t * slope)) {
        hi = t;
      } else if (fn.gradient.dot(d) < c2 * slope) {
        lo = t;
      } else {
        accepted = true;
        break;
      }
      t = std::isinf(hi) ? 2.0 * lo : 0.5 * (lo + hi);
      if (std::isinf(hi) && t == 0.0) t = 1.0;
    }
    if (fn.value < out.value) {
      out.value = fn.value;
      out.x = xn;
    }
    if (!accepted && !(fn.value < f.value)) {  // no progress along d
      out.reason = "line search failed";
      break;
    }
    stalled = (f.value - fn.value <= rel_tol * std::abs(f.value)) ? stalled + 1 : 0;
    bool restart = false;
    if (stall > 0 && stalled >= stall) {
      if (restarts >= max_restarts) {
        out.reason = "stalled";
        break;
      }
      ++restarts;  // restart from the identity (the iterate and the best point are kept)
      stalled = 0;
      restart = true;
    }
    const Eigen::VectorXd s = xn - x, y = fn.gradient - f.gradient;
    const double sy = s.dot(y);
    if (restart) {
      H.setIdentity();
      fresh = true;
    } else if (sy > 0.0) {
      if (fresh) H *= sy / y.squaredNorm();
      fresh = false;
      const double rho = 1.0 / sy;
      const Eigen::MatrixXd V = Eigen::MatrixXd::Identity(n, n) - rho * s * y.transpose();
      H = V * H * V.transpose() + rho * s * s.transpose();
    }
    x = xn;
    f = fn;
    if (window.window > 0) {
      history.push_back(f.value);
      const std::size_t k = history.size() - 1;
      const std::size_t w = static_cast<std::size_t>(window.window);
      if (k >= w && f.value > target && f.value > (1.0 - window.window_progress) * history[k - w]) {
        out.reason = "no progress over the window";
        break;
      }
    }
  }
  return out;
}

}  // namespace ftc::tuner
