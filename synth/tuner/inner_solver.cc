#include "synth/tuner/inner_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

namespace ftc::tuner {

namespace {

// Evaluates the epigraph, caches the last point (solvers ask for objective and constraints
// separately at the same point) and remembers the best point by the merit order.
class Tracker {
 public:
  explicit Tracker(const EpigraphProblem& problem) : problem_(problem) {}

  // An evaluation is counted (and offered to the merit order and the stall history) exactly
  // when the point or the need for the Jacobian is new, as if each request without the
  // Jacobian were evaluated without it. The Jacobian is always computed, though: the goals
  // compute the gradient at their active grid point anyway (OnGrid), so it costs little, and
  // SLSQP asks again with the Jacobian at the point its line search has just accepted, which
  // then needs no new evaluation (about an eighth of the evaluations of a synthesis). The
  // values are the same bits either way (the spectral abscissa's eigenvalues do not depend on
  // whether eigenvectors are computed).
  const EpigraphEvaluation& At(const Eigen::VectorXd& z, bool with_jacobian) {
    if (!(has_ && z == z_ && (requested_jacobian_ || !with_jacobian))) {
      if (!(has_ && z == z_)) {
        last_ = problem_.Evaluate(z, /*with_jacobian=*/true);
        z_ = z;
        has_ = true;
      }
      requested_jacobian_ = with_jacobian;
      ++evaluations_;
      Consider(z, last_);
      history_.push_back(best_violation_ <= 1e-12 ? best_soft_
                                                  : std::numeric_limits<double>::infinity());
    }
    return last_;
  }

  // InnerOptions' stopping rule on relative progress: the best feasible worst soft value now
  // against the one `window` evaluations ago.
  bool Stalled(int window, double progress) const {
    if (window <= 0 || static_cast<int>(history_.size()) <= window) return false;
    const double now = history_.back();
    const double then = history_[history_.size() - 1 - static_cast<std::size_t>(window)];
    if (!std::isfinite(now) || !std::isfinite(then)) return false;
    return then - now <= progress * std::abs(then);
  }

  InnerResult Best(std::string status) const {
    InnerResult r;
    r.z = best_z_;
    r.worst_soft = best_soft_;
    r.worst_hard = best_hard_;
    r.violation = best_violation_;
    r.evaluations = evaluations_;
    r.status = std::move(status);
    return r;
  }

 private:
  void Consider(const Eigen::VectorXd& z, const EpigraphEvaluation& e) {
    // Violation of the constraints that do not involve t: stability (the abscissa row is
    // alpha + min_decay <= 0, approximated here by alpha <= 0) and hard goals.
    const double violation = std::max({0.0, e.max_abscissa, e.worst_hard - 1.0});
    const bool better = !has_best_ || violation < best_violation_ - 1e-12 ||
                        (violation <= best_violation_ + 1e-12 && e.worst_soft < best_soft_);
    if (better) {
      has_best_ = true;
      best_z_ = z;
      best_z_[z.size() - 1] = e.worst_soft;
      best_soft_ = e.worst_soft;
      best_hard_ = e.worst_hard;
      best_violation_ = violation;
    }
  }

  const EpigraphProblem& problem_;
  Eigen::VectorXd z_;
  EpigraphEvaluation last_;
  bool has_ = false, requested_jacobian_ = false;
  int evaluations_ = 0;
  std::vector<double> history_;  // best feasible worst soft value after each evaluation
  bool has_best_ = false;
  Eigen::VectorXd best_z_;
  double best_soft_ = 0.0, best_hard_ = 0.0, best_violation_ = 0.0;
};

struct NloptData {
  Tracker* tracker;
  nlopt::opt* opt;
  int stall_window;
  double stall_progress;
};

double NloptObjective(unsigned nz, const double* z, double* grad, void* data) {
  (void)data;
  if (grad != nullptr) {
    std::fill(grad, grad + nz, 0.0);
    grad[nz - 1] = 1.0;
  }
  return z[nz - 1];
}

void NloptConstraints(unsigned m, double* result, unsigned nz, const double* z, double* grad,
                      void* data) {
  auto* d = static_cast<NloptData*>(data);
  const Eigen::VectorXd zz = Eigen::Map<const Eigen::VectorXd>(z, nz);
  const EpigraphEvaluation& e = d->tracker->At(zz, grad != nullptr);
  for (unsigned i = 0; i < m; ++i) result[i] = e.c[i];
  if (d->tracker->Stalled(d->stall_window, d->stall_progress)) d->opt->force_stop();
  if (grad != nullptr) {
    // NLopt wants grad[i * n + j] = d c_i / d z_j (row-major).
    for (unsigned i = 0; i < m; ++i) {
      for (unsigned j = 0; j < nz; ++j) grad[i * nz + j] = e.jacobian(i, j);
    }
  }
}

InnerResult SolveSlsqp(const EpigraphProblem& problem, const Eigen::VectorXd& z0,
                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const InnerOptions& options) {
  const int n = problem.num_params();
  const int m = problem.num_constraints();
  Tracker tracker(problem);
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n + 1));
  NloptData data{&tracker, &opt, options.stall_window, options.stall_progress};
  std::vector<double> lb(n + 1), ub(n + 1);
  for (int i = 0; i < n; ++i) {
    lb[i] = lower[i];
    ub[i] = upper[i];
  }
  lb[n] = -kValueCap;
  ub[n] = kValueCap;
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_min_objective(NloptObjective, nullptr);
  opt.add_inequality_mconstraint(NloptConstraints, &data, std::vector<double>(m, 1e-9));
  opt.set_xtol_rel(options.relative_tolerance);
  opt.set_ftol_rel(options.relative_tolerance * 0.1);
  opt.set_maxeval(options.max_evaluations);
  std::vector<double> z(z0.data(), z0.data() + z0.size());
  for (int i = 0; i < n; ++i) z[i] = std::clamp(z[i], lb[i], ub[i]);
  // Start t just above the largest soft value, so that the start is feasible in t.
  const EpigraphEvaluation e0 =
      tracker.At(Eigen::Map<const Eigen::VectorXd>(z.data(), n + 1), false);
  z[n] = std::min(kValueCap, e0.worst_soft * (1 + 1e-6) + 1e-9);
  std::string status;
  try {
    double f = 0.0;
    const nlopt::result r = opt.optimize(z, f);
    status = "nlopt result " + std::to_string(static_cast<int>(r));
  } catch (const nlopt::roundoff_limited&) {
    status = "nlopt roundoff limited";
  } catch (const nlopt::forced_stop&) {
    status = tracker.Stalled(options.stall_window, options.stall_progress) ? "stalled"
                                                                           : "nlopt forced stop";
  } catch (const std::runtime_error& ex) {
    status = std::string("nlopt failure: ") + ex.what();
  }
  return tracker.Best(status);
}

// Ipopt's TNLP over z = [x; t] with a dense Jacobian and a quasi-Newton Hessian.
class EpigraphTnlp : public Ipopt::TNLP {
 public:
  EpigraphTnlp(const EpigraphProblem& problem, Tracker& tracker, const Eigen::VectorXd& z0,
               const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
      : problem_(problem), tracker_(tracker), z0_(z0), lower_(lower), upper_(upper) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = problem_.num_params() + 1;
    m = problem_.num_constraints();
    nnz_jac_g = n * m;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (Ipopt::Index i = 0; i + 1 < n; ++i) {
      x_l[i] = lower_[i];
      x_u[i] = upper_[i];
    }
    x_l[n - 1] = -kValueCap;
    x_u[n - 1] = kValueCap;
    for (Ipopt::Index i = 0; i < m; ++i) {
      g_l[i] = -2e19;
      g_u[i] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) {
      for (Ipopt::Index i = 0; i < n; ++i) x[i] = z0_[i];
    }
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj) override {
    obj = x[n - 1];
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* g) override {
    std::fill(g, g + n, 0.0);
    g[n - 1] = 1.0;
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    const EpigraphEvaluation& e = tracker_.At(Eigen::Map<const Eigen::VectorXd>(x, n), false);
    for (Ipopt::Index i = 0; i < m; ++i) g[i] = e.c[i];
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      Ipopt::Index k = 0;
      for (Ipopt::Index i = 0; i < m; ++i) {
        for (Ipopt::Index j = 0; j < n; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      }
      return true;
    }
    const EpigraphEvaluation& e = tracker_.At(Eigen::Map<const Eigen::VectorXd>(x, n), true);
    Ipopt::Index k = 0;
    for (Ipopt::Index i = 0; i < m; ++i) {
      for (Ipopt::Index j = 0; j < n; ++j, ++k) values[k] = e.jacobian(i, j);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number*,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = static_cast<int>(status);
  }
  int status() const { return status_; }

 private:
  const EpigraphProblem& problem_;
  Tracker& tracker_;
  Eigen::VectorXd z0_, lower_, upper_;
  int status_ = -1;
};

InnerResult SolveIpopt(const EpigraphProblem& problem, const Eigen::VectorXd& z0,
                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const InnerOptions& options) {
  const int n = problem.num_params();
  Tracker tracker(problem);
  Eigen::VectorXd z = z0;
  for (int i = 0; i < n; ++i) z[i] = std::clamp(z[i], lower[i], upper[i]);
  const EpigraphEvaluation e0 = tracker.At(z, false);
  z[n] = std::min(kValueCap, e0.worst_soft * 1.01 + 1e-6);
  // Debian's Ipopt uses the sequential MUMPS, which keeps global state: one Ipopt solve at a
  // time across threads (parallel starts then wait here; SLSQP runs concurrently).
  static std::mutex ipopt_mutex;
  const std::lock_guard<std::mutex> lock(ipopt_mutex);
  Ipopt::SmartPtr<EpigraphTnlp> nlp = new EpigraphTnlp(problem, tracker, z, lower, upper);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", options.max_evaluations);
  app->Options()->SetNumericValue("tol", options.relative_tolerance);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  std::string status;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    status = "ipopt initialisation failed";
  } else {
    const Ipopt::ApplicationReturnStatus s = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
    status = "ipopt status " + std::to_string(static_cast<int>(s));
  }
  return tracker.Best(status);
}

}  // namespace

InnerResult SolveInner(const EpigraphProblem& problem, const Eigen::VectorXd& z0,
                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const InnerOptions& options) {
  if (options.solver == Solver::kIpopt) return SolveIpopt(problem, z0, lower, upper, options);
  return SolveSlsqp(problem, z0, lower, upper, options);
}

}  // namespace ftc::tuner
