#include "synth/lti/hinf_norm.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Jacobi>

#include "synth/lti/frequency_response.h"
#include "synth/lti/numerical_error.h"
#include "synth/lti/poles.h"

namespace ftc::lti {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The imaginary-axis test of step 3. An eigenvalue j w of the exact H(gamma) is computed with
// a real part of about eps |H| kappa(lambda), and its condition number kappa grows with the
// non-normality of H and without bound near a tangency (a local peak of sigma_max at height
// gamma, where two crossings meet). A test of width 1e-6 |lambda| + 100 eps |H|_1 rejected a
// crossing computed with Re = 2.4e-6 at |lambda| = 0.65 (|H|_1 = 6.5e7), and with it the
// interval of the highest peak: the norm came out 0.29 % low (tests/lti/hinf_stress_test.cc,
// "MissedPeakRegression"). A missed candidate can lose an interval, a spurious one costs one
// evaluation of sigma_max, so every eigenvalue within the sector |Re| <= kCandidateSector |lambda|
// of the axis (or within the absolute 100 eps |H|_1) is a candidate; an eigenvalue truly off
// the axis there only splits an interval, whose midpoints are still evaluated.
constexpr double kCandidateSector = 1e-2;
// Brent's stopping tolerance, relative in w: for a resonance of damping zeta the peak value
// errs by about (kBrentRelTol / zeta)^2 relative, 1e-14 at zeta = 1e-4.
constexpr double kBrentRelTol = 1e-11;
constexpr int kBrentMaxIter = 100;
// Largest relative error in a candidate frequency accepted from the squared Hamiltonian.
constexpr double kSquaredRelError = 1e-9;
constexpr int kBracketMaxSteps = 60;
constexpr double kGolden = 0.3819660112501051;  // (3 - sqrt(5)) / 2
constexpr double kPhi = 1.618033988749895;

// The eigenvalues of a real quasi-triangular Schur form T (1 x 1 and 2 x 2 diagonal blocks;
// Eigen's RealSchur leaves only complex-conjugate pairs in 2 x 2 blocks).
void SchurEigenvalues(const Eigen::MatrixXd& T, std::vector<std::complex<double>>& out) {
  out.clear();
  const Eigen::Index n = T.rows();
  Eigen::Index i = 0;
  while (i < n) {
    if (i + 1 == n || T(i + 1, i) == 0.0) {
      out.emplace_back(T(i, i), 0.0);
      ++i;
      continue;
    }
    // Block [a b; c d]: lambda = d + p +- j z, p = (a - d)/2, z = sqrt(|p^2 + b c|) (as Eigen's
    // EigenSolver, with the same overflow-safe scaling).
    const double p = 0.5 * (T(i, i) - T(i + 1, i + 1));
    const double t0 = T(i + 1, i);
    const double t1 = T(i, i + 1);
    const double maxval = std::max({std::abs(p), std::abs(t0), std::abs(t1)});
    const double p0 = p / maxval;
    const double z = maxval * std::sqrt(std::abs(p0 * p0 + (t0 / maxval) * (t1 / maxval)));
    out.emplace_back(T(i + 1, i + 1) + p, z);
    out.emplace_back(T(i + 1, i + 1) + p, -z);
    i += 2;
  }
}

// The eigenvalues of an upper Hessenberg matrix H by the Francis double-shift QR algorithm,
// without the Schur form: Eigen's RealSchur::computeFromHessenberg (Eigen 3.4, RealSchur.h)
// with the transformations from the left applied only to columns <= iu, the bottom of the
// active window [il, iu], instead of to whole rows: the columns right of iu belong to the part
// already deflated (iu only decreases), so no later step reads them (LAPACK dlahqr with
// WANTT = false restricts the same way). The updates from the right stay on rows 0..iu as in
// RealSchur: RealSchur leaves a negligible subdiagonal entry T(il, il-1) in place when it
// splits, so a later window can grow above il and read those rows. Every entry that is read is
// computed by the same operations as in RealSchur, so the eigenvalues are bitwise those of
// RealSchur::computeFromHessenberg + SchurEigenvalues (checked on 20000 random, modal and
// near-Jordan Hessenberg matrices, n = 1..41, during development).
class HessenbergEigenvalues {
 public:
  // Returns false when the iteration cap (40 n sweeps, as RealSchur) is reached.
  bool Compute(const Eigen::MatrixXd& H, std::vector<std::complex<double>>& out) {
    t_ = H;
    const Eigen::Index size = t_.cols();
    work_.resize(size);
    double* workspace = work_.data();
    const Eigen::Index max_iters = 40 * size;
    Eigen::Index iu = size - 1, iter = 0, total_iter = 0;
    double exshift = 0.0;
    double norm = 0.0;
    for (Eigen::Index j = 0; j < size; ++j) {
      norm += t_.col(j).segment(0, std::min(size, j + 2)).cwiseAbs().sum();
    }
    const double consider_as_zero =
        std::max(norm * kEps * kEps, std::numeric_limits<double>::min());
    if (norm != 0.0) {
      while (iu >= 0) {
        const Eigen::Index il = FindSmallSubdiagEntry(iu, consider_as_zero);
        if (il == iu) {  // one root found
          t_(iu, iu) = t_(iu, iu) + exshift;
          if (iu > 0) t_(iu, iu - 1) = 0.0;
          --iu;
          iter = 0;
        } else if (il == iu - 1) {  // two roots found
          SplitOffTwoRows(iu, exshift);
          iu -= 2;
          iter = 0;
        } else {
          Eigen::Vector3d first = Eigen::Vector3d::Zero(), shift;
          ComputeShift(iu, iter, exshift, shift);
          ++iter;
          ++total_iter;
          if (total_iter > max_iters) break;
          Eigen::Index im;
          InitFrancisStep(il, iu, shift, im, first);
          FrancisStep(il, im, iu, first, workspace);
        }
      }
    }
    if (total_iter > max_iters) return false;
    SchurEigenvalues(t_, out);
    return true;
  }

 private:
  Eigen::Index FindSmallSubdiagEntry(Eigen::Index iu, double consider_as_zero) const {
    Eigen::Index res = iu;
    while (res > 0) {
      double s = std::abs(t_(res - 1, res - 1)) + std::abs(t_(res, res));
      s = std::max(s * kEps, consider_as_zero);
      if (std::abs(t_(res, res - 1)) <= s) break;
      --res;
    }
    return res;
  }

  // Rows iu-1, iu decouple: standardise the 2 x 2 block (real eigenvalues: triangular); the
  // rotation from the left on columns iu-1, iu only (RealSchur: iu-1..size-1).
  void SplitOffTwoRows(Eigen::Index iu, double exshift) {
    const double p = 0.5 * (t_(iu - 1, iu - 1) - t_(iu, iu));
    const double q = p * p + t_(iu, iu - 1) * t_(iu - 1, iu);
    t_(iu, iu) += exshift;
    t_(iu - 1, iu - 1) += exshift;
    if (q >= 0.0) {
      const double z = std::sqrt(std::abs(q));
      Eigen::JacobiRotation<double> rot;
      if (p >= 0.0)
        rot.makeGivens(p + z, t_(iu, iu - 1));
      else
        rot.makeGivens(p - z, t_(iu, iu - 1));
      t_.middleCols(iu - 1, 2).applyOnTheLeft(iu - 1, iu, rot.adjoint());
      t_.topRows(iu + 1).applyOnTheRight(iu - 1, iu, rot);
      t_(iu, iu - 1) = 0.0;
    }
    if (iu > 1) t_(iu - 1, iu - 2) = 0.0;
  }

  void ComputeShift(Eigen::Index iu, Eigen::Index iter, double& exshift, Eigen::Vector3d& shift) {
    shift(0) = t_(iu, iu);
    shift(1) = t_(iu - 1, iu - 1);
    shift(2) = t_(iu, iu - 1) * t_(iu - 1, iu);
    if (iter == 10) {  // exceptional shift (as RealSchur: the whole diagonal 0..iu)
      exshift += shift(0);
      for (Eigen::Index i = 0; i <= iu; ++i) t_(i, i) -= shift(0);
      const double s = std::abs(t_(iu, iu - 1)) + std::abs(t_(iu - 1, iu - 2));
      shift(0) = 0.75 * s;
      shift(1) = 0.75 * s;
      shift(2) = -0.4375 * s * s;
    }
    if (iter == 30) {
      double s = (shift(1) - shift(0)) / 2.0;
      s = s * s + shift(2);
      if (s > 0.0) {
        s = std::sqrt(s);
        if (shift(1) < shift(0)) s = -s;
        s = s + (shift(1) - shift(0)) / 2.0;
        s = shift(0) - shift(2) / s;
        exshift += s;
        for (Eigen::Index i = 0; i <= iu; ++i) t_(i, i) -= s;
        shift.setConstant(0.964);
      }
    }
  }

  void InitFrancisStep(Eigen::Index il, Eigen::Index iu, const Eigen::Vector3d& shift,
                       Eigen::Index& im, Eigen::Vector3d& v) const {
    for (im = iu - 2; im >= il; --im) {
      const double tmm = t_(im, im);
      const double r = shift(0) - tmm;
      const double s = shift(1) - tmm;
      v(0) = (r * s - shift(2)) / t_(im + 1, im) + t_(im, im + 1);
      v(1) = t_(im + 1, im + 1) - tmm - r - s;
      v(2) = t_(im + 2, im + 1);
      if (im == il) break;
      const double lhs = t_(im, im - 1) * (std::abs(v(1)) + std::abs(v(2)));
      const double rhs =
          v(0) * (std::abs(t_(im - 1, im - 1)) + std::abs(tmm) + std::abs(t_(im + 1, im + 1)));
      if (std::abs(lhs) < kEps * rhs) break;
    }
  }

  // A Francis double-shift step: from the left on columns k..iu (RealSchur: k..size-1), from
  // the right on rows 0..min(iu, k+3) as RealSchur.
  void FrancisStep(Eigen::Index il, Eigen::Index im, Eigen::Index iu, const Eigen::Vector3d& first,
                   double* workspace) {
    for (Eigen::Index k = im; k <= iu - 2; ++k) {
      const bool first_iteration = (k == im);
      Eigen::Vector3d v;
      if (first_iteration)
        v = first;
      else
        v = t_.block<3, 1>(k, k - 1);
      double tau, beta;
      Eigen::Matrix<double, 2, 1> ess;
      v.makeHouseholder(ess, tau, beta);
      if (beta != 0.0) {
        if (first_iteration && k > il)
          t_(k, k - 1) = -t_(k, k - 1);
        else if (!first_iteration)
          t_(k, k - 1) = beta;
        ApplyLeft3(k, k, iu, ess, tau);
        ApplyRight3(std::min(iu, k + 3), k, ess, tau);
      }
    }
    Eigen::Matrix<double, 2, 1> v = t_.block<2, 1>(iu - 1, iu - 2);
    double tau, beta;
    Eigen::Matrix<double, 1, 1> ess;
    v.makeHouseholder(ess, tau, beta);
    if (beta != 0.0) {
      t_(iu - 1, iu - 2) = beta;
      t_.block(iu - 1, iu - 1, 2, 2).applyHouseholderOnTheLeft(ess, tau, workspace);
      t_.block(0, iu - 1, iu + 1, 2).applyHouseholderOnTheRight(ess, tau, workspace);
    }
    for (Eigen::Index i = im + 2; i <= iu; ++i) {
      t_(i, i - 2) = 0.0;
      if (i > im + 2) t_(i, i - 3) = 0.0;
    }
  }

  // The reflector I - tau v v^T, v = (1, e1, e2), from the left on rows r..r+2, columns
  // c0..c1, and from the right on columns c..c+2, rows 0..r1, as scalar loops with the
  // operations of Eigen's applyHouseholderOnTheLeft/Right in the same order:
  //   t = (e1 x1 + e2 x2) + x0,  x0 -= tau t,  x1 -= (tau e1) t,  x2 -= (tau e2) t
  // (a two-term sum does not depend on the order of its terms), so the results are bitwise
  // those of the Eigen calls, without their per-call overhead on 3-row blocks.
  void ApplyLeft3(Eigen::Index r, Eigen::Index c0, Eigen::Index c1,
                  const Eigen::Matrix<double, 2, 1>& e, double tau) {
    const double te1 = tau * e(0), te2 = tau * e(1);
    for (Eigen::Index j = c0; j <= c1; ++j) {
      double* col = &t_(r, j);
      const double t = (e(0) * col[1] + e(1) * col[2]) + col[0];
      col[0] -= tau * t;
      col[1] -= t * te1;
      col[2] -= t * te2;
    }
  }
  void ApplyRight3(Eigen::Index r1, Eigen::Index c, const Eigen::Matrix<double, 2, 1>& e,
                   double tau) {
    double* x0 = &t_(0, c);
    double* x1 = &t_(0, c + 1);
    double* x2 = &t_(0, c + 2);
    for (Eigen::Index i = 0; i <= r1; ++i) {
      const double t = (x1[i] * e(0) + x2[i] * e(1)) + x0[i];
      const double tt = tau * t;
      x0[i] -= tt;
      x1[i] -= e(0) * tt;
      x2[i] -= e(1) * tt;
    }
  }

  Eigen::MatrixXd t_;
  Eigen::VectorXd work_;
};

// Evaluates w -> sigma_max(G(j clamp(w, low, high))) with one workspace, counting calls. The
// clamp restricts every search to the frequency band: outside it the function takes its edge
// values, so its supremum is the supremum over the band.
// A frequency where jw I - A is numerically singular (FrequencyResponse refuses it): a pole
// within rounding of the axis although the stability test passed. sigma_max is unbounded to
// working precision there, so the norm is reported as +infinity at that frequency (an upper
// bound, never a value below the true norm).
struct PoleOnAxis {
  double w;
};

class Gain {
 public:
  Gain(const FrequencyResponse& fr, double low, double high) : fr_(fr), low_(low), high_(high) {}
  double operator()(double w) {
    ++evaluations_;
    const double wc = std::clamp(w, low_, high_);
    try {
      return fr_.MaxSingularValue(wc, ws_);
    } catch (const EvaluatedAtPole&) {
      throw PoleOnAxis{wc};
    }
  }
  int evaluations() const { return evaluations_; }

 private:
  const FrequencyResponse& fr_;
  double low_, high_;
  FrequencyResponse::Workspace ws_;
  int evaluations_ = 0;
};

struct Point {
  double w;
  double f;
};

// Brent's method for a local maximum of f on [a, b] starting from x in [a, b] with f(x) = fx
// (R.P. Brent, "Algorithms for Minimization without Derivatives", 1973, ch. 5, procedure
// localmin, applied to -f). Never returns a point worse than x.
Point BrentMaximise(Gain& f, double a, double b, Point x0) {
  double x = x0.w, w = x0.w, v = x0.w;
  double fx = -x0.f, fw = fx, fv = fx;  // minimise -f
  double d = 0.0, e = 0.0;
  const double abs_tol = 1e-3 * kBrentRelTol * (b - a) + std::numeric_limits<double>::min();
  for (int it = 0; it < kBrentMaxIter; ++it) {
    const double xm = 0.5 * (a + b);
    const double tol1 = kBrentRelTol * std::abs(x) + abs_tol;
    const double tol2 = 2.0 * tol1;
    if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) break;  // |x - m| <= 2 tol - (b - a)/2
    bool golden = true;
    if (std::abs(e) > tol1) {
      // Parabola through (x, fx), (w, fw), (v, fv): step p / q.
      double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double etemp = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * etemp) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;  // parabolic step
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = (xm >= x) ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = (x >= xm) ? a - x : b - x;
      d = kGolden * e;  // golden-section step into the larger part
    }
    const double u = (std::abs(d) >= tol1) ? x + d : x + (d > 0.0 ? tol1 : -tol1);
    const double fu = -f(u);
    if (fu <= fx) {
      if (u >= x)
        a = x;
      else
        b = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      if (u < x)
        a = u;
      else
        b = u;
      if (fu <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u;
        fv = fu;
      }
    }
  }
  return {x, -fx};
}

// A local maximum of f near x0 > 0: bracket by golden expansion from x0 +- h (kept in w >= 0),
// then Brent. Never returns a point worse than x0.
Point LocalMaximum(Gain& f, Point x0, double h) {
  double lo = std::max(0.0, x0.w - h);
  double hi = x0.w + h;
  const double flo = f(lo);
  const double fhi = f(hi);
  if (x0.f >= flo && x0.f >= fhi) return BrentMaximise(f, lo, hi, x0);
  // Walk uphill: (a, m, b) with f(m) > f(a) until f(b) <= f(m).
  const bool right = fhi >= flo;
  double a = x0.w;
  Point m = right ? Point{hi, fhi} : Point{lo, flo};
  for (int k = 0; k < kBracketMaxSteps; ++k) {
    double b = m.w + kPhi * (m.w - a);
    if (b <= 0.0) b = 0.0;
    const double fb = f(b);
    if (fb <= m.f) {
      return right ? BrentMaximise(f, a, b, m) : BrentMaximise(f, b, a, m);
    }
    if (b == 0.0) return {b, fb};  // increasing towards DC: w = 0 is the stationary point
    a = m.w;
    m = {b, fb};
  }
  return m;  // no bracket within the step cap (a gain still rising at huge w): best seen
}

// The blocks of H(gamma) = [F G; Q -F^T] of the header, for the realisation (A, B, C, D):
//   F = A - B R^{-1} D^T C,  G = -gamma B R^{-1} B^T,  Q = gamma C^T S^{-1} C  (G, Q symmetric).
// Also returned: the factors G = Gl Gr (Gl = gamma B, Gr = (-R)^{-1} B^T) and
// Q = Ql Qr (Ql = C^T, Qr = -gamma (-S)^{-1} C), of rank nu and ny.
struct LowRank {
  Eigen::MatrixXd gl, gr, ql, qr;
};

void HamiltonianBlocks(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                       const Eigen::MatrixXd& D, double gamma, Eigen::MatrixXd& F,
                       Eigen::MatrixXd& G, Eigen::MatrixXd& Q, LowRank& lr_out) {
  const Eigen::Index m = B.cols();
  const Eigen::Index p = C.rows();
  const double g2 = gamma * gamma;
  // -R = gamma^2 I - D^T D and -S = gamma^2 I - D D^T are positive definite for gamma > sigma(D).
  Eigen::MatrixXd minus_r = g2 * Eigen::MatrixXd::Identity(m, m);
  minus_r.noalias() -= D.transpose() * D;
  Eigen::MatrixXd minus_s = g2 * Eigen::MatrixXd::Identity(p, p);
  minus_s.noalias() -= D * D.transpose();
  const Eigen::LDLT<Eigen::MatrixXd> lr(minus_r);
  const Eigen::LDLT<Eigen::MatrixXd> ls(minus_s);
  const Eigen::MatrixXd rinv_dtc = lr.solve(D.transpose() * C);  // (-R)^{-1} D^T C
  const Eigen::MatrixXd rinv_bt = lr.solve(B.transpose());       // (-R)^{-1} B^T
  const Eigen::MatrixXd sinv_c = ls.solve(C);                    // (-S)^{-1} C
  F = A;
  F.noalias() += B * rinv_dtc;                      // F = A - B R^{-1} D^T C
  G.noalias() = gamma * (B * rinv_bt);              // G = -gamma B R^{-1} B^T
  Q.noalias() = -gamma * (C.transpose() * sinv_c);  // Q = gamma C^T S^{-1} C
  lr_out.gl = gamma * B;
  lr_out.gr = rinv_bt;
  lr_out.ql = C.transpose();
  lr_out.qr = -gamma * sinv_c;
}

// Unstructured path: the eigenvalues of the balanced 2n x 2n H by the real QR algorithm.
void HamiltonianEigenvaluesDense(const Eigen::MatrixXd& F, const Eigen::MatrixXd& G,
                                 const Eigen::MatrixXd& Q, Eigen::MatrixXd& H,
                                 Eigen::RealSchur<Eigen::MatrixXd>& schur,
                                 std::vector<std::complex<double>>& eig, double& norm1) {
  const Eigen::Index n = F.rows();
  H.resize(2 * n, 2 * n);
  H << F, G, Q, -F.transpose();
  BalanceDiagonal(H);  // exact similarity: same eigenvalues, better conditioned QR
  norm1 = H.cwiseAbs().colwise().sum().maxCoeff();
  schur.compute(H, /*computeU=*/false);
  if (schur.info() != Eigen::Success) {
    throw NumericalError("HinfNorm: the QR algorithm for the Hamiltonian did not converge");
  }
  SchurEigenvalues(schur.matrixT(), eig);
}

// Van Loan's square-reduced method (C. Van Loan, "A symplectic method for approximating all the
// eigenvalues of a Hamiltonian matrix", Linear Algebra Appl. 61 (1984) 233-251):
//   M = H^2 = [X Y; Z X^T],  X = F^2 + G Q,  Y = F G - (F G)^T,  Z = Q F - (Q F)^T
// is skew-Hamiltonian; an orthogonal symplectic U (reflectors diag(P, P) and rotations in the
// planes (k, n + k)) gives U^T M U = [X~ Y~; 0 X~^T] with X~ upper Hessenberg (the PVL form), so
// the eigenvalues mu of X~ are those of H^2 and lambda(H) = +-sqrt(mu). The QR algorithm then
// runs on n x n instead of 2n x 2n. Eigenvalues of small modulus lose accuracy (error
// ~ eps |H|^2 / |lambda|), which is harmless here: candidates are verified by evaluation.
void SquaredHamiltonianEigenvalues(const Eigen::MatrixXd& F, const LowRank& lr, Eigen::MatrixXd& M,
                                   HessenbergEigenvalues& hqr,
                                   std::vector<std::complex<double>>& mu, double& norm1) {
  const Eigen::Index n = F.rows();
  M.resize(2 * n, 2 * n);
  auto X = M.topLeftCorner(n, n);
  // Products through the rank-nu and rank-ny factors: O(n^2 (nu + ny)) besides F^2.
  const Eigen::MatrixXd glk = lr.gl * (lr.gr * lr.ql);  // n x ny: Gl (Gr Ql)
  X.noalias() = F * F;
  X.noalias() += glk * lr.qr;  // X = F^2 + G Q
  const Eigen::MatrixXd fgl = F * lr.gl;
  M.topRightCorner(n, n).noalias() = fgl * lr.gr;  // F G = (F Gl) Gr
  const Eigen::MatrixXd qrf = lr.qr * F;
  M.bottomLeftCorner(n, n).noalias() = lr.ql * qrf;  // Q F = Ql (Qr F)
  const Eigen::MatrixXd fg = M.topRightCorner(n, n);
  const Eigen::MatrixXd qf = M.bottomLeftCorner(n, n);
  M.topRightCorner(n, n) -= fg.transpose();                       // Y = F G - G F^T
  M.bottomLeftCorner(n, n) -= qf.transpose();                     // Z = Q F - F^T Q
  M.bottomRightCorner(n, n) = M.topLeftCorner(n, n).transpose();  // X^T
  norm1 = M.cwiseAbs().colwise().sum().maxCoeff();
  Eigen::VectorXd ess(n);
  Eigen::VectorXd work(2 * n);
  auto reflect = [&](Eigen::Index r0, Eigen::Index len, Eigen::Index col, Eigen::Index row_src) {
    // Reflector P annihilating M(row_src + 1 .. row_src + len - 1, col); applied as
    // diag(P, P) on rows/columns r0 .. r0 + len - 1 and n + r0 .. n + r0 + len - 1.
    double tau = 0.0, beta = 0.0;
    auto e = ess.head(len - 1);
    M.col(col).segment(row_src, len).makeHouseholder(e, tau, beta);
    // Left: columns < col of these rows are already (rounding-level) zero and never read again.
    for (const Eigen::Index r : {r0, n + r0}) {
      M.block(r, col, len, 2 * n - col).applyHouseholderOnTheLeft(e, tau, work.data());
    }
    for (const Eigen::Index r : {r0, n + r0}) {
      M.middleCols(r, len).applyHouseholderOnTheRight(e, tau, work.data());
    }
  };
  for (Eigen::Index j = 0; j + 1 < n; ++j) {
    const Eigen::Index len = n - j - 1;              // rows j+1 .. n-1 of a block
    if (len > 1) reflect(j + 1, len, j, n + j + 1);  // Z(j+2:n, j) = 0
    // Rotation in the plane (j+1, n+j+1): Z(j+1, j) = 0 using X(j+1, j).
    const Eigen::Index r1 = j + 1, r2 = n + j + 1;
    const double a = M(r1, j), b = M(r2, j);
    if (b != 0.0) {
      const double r = std::hypot(a, b);
      const double c = a / r, s = b / r;
      for (Eigen::Index k = 0; k < 2 * n; ++k) {  // rows: [r1; r2] <- [c s; -s c] [r1; r2]
        const double t1 = M(r1, k), t2 = M(r2, k);
        M(r1, k) = c * t1 + s * t2;
        M(r2, k) = -s * t1 + c * t2;
      }
      for (Eigen::Index k = 0; k < 2 * n; ++k) {  // columns: [c1 c2] <- [c1 c2] [c -s; s c]
        const double t1 = M(k, r1), t2 = M(k, r2);
        M(k, r1) = c * t1 + s * t2;
        M(k, r2) = -s * t1 + c * t2;
      }
    }
    if (len > 1) reflect(j + 1, len, j, j + 1);  // X(j+2:n, j) = 0
  }
  Eigen::MatrixXd xh = M.topLeftCorner(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i) xh(i, j) = 0.0;  // rounding-level entries
  if (!hqr.Compute(xh, mu)) {
    throw NumericalError("HinfNorm: the QR algorithm for the squared Hamiltonian did not converge");
  }
}

}  // namespace

namespace {
HinfNormResult LevelSets(const FrequencyResponse& fr,
                         const std::vector<std::complex<double>>& poles, double sigma_d,
                         double min_abs, const HinfNormOptions& options, Gain& gain);
}  // namespace

HinfNormResult HinfNorm(const StateSpace& sys, const HinfNormOptions& options) {
  if (const std::string problem = sys.Validate(); !problem.empty()) {
    throw std::invalid_argument("HinfNorm: " + problem);
  }
  const double tol = options.relative_tolerance;
  if (!(tol >= 0.0 && tol < 1.0) || options.max_iterations < 1 ||
      options.max_test_frequencies < 0) {
    std::ostringstream o;
    o << "HinfNorm: need 0 <= relative_tolerance < 1, max_iterations >= 1 and "
         "max_test_frequencies >= 0, got "
      << tol << ", " << options.max_iterations << " and " << options.max_test_frequencies;
    throw std::invalid_argument(o.str());
  }
  const double low = options.frequency_low, high = options.frequency_high;
  if (!(low >= 0.0) || !std::isfinite(low) || !(high > low)) {
    std::ostringstream o;
    o << "HinfNorm: need 0 <= frequency_low < frequency_high, got " << low << " and " << high;
    throw std::invalid_argument(o.str());
  }
  const Eigen::Index n = sys.A.rows();
  // Static gain: G(s) = D everywhere; the supremum is attained at w = 0 (and everywhere).
  const double sigma_d = MaxSingularValue(Eigen::MatrixXcd(sys.D.cast<std::complex<double>>()));
  if (n == 0) return {sigma_d, 0.0, true, 0, true};

  const FrequencyResponse fr(sys);  // balanced Hessenberg realisation (H_A, B_h, C_h, D)
  const Eigen::MatrixXd& a = fr.hessenberg();

  // Poles: real Schur form of the (already Hessenberg) A, eigenvalues only.
  std::vector<std::complex<double>> poles;
  poles.reserve(static_cast<std::size_t>(2 * n));
  HessenbergEigenvalues hqr;
  if (!hqr.Compute(a, poles)) {
    throw NumericalError("HinfNorm: the QR algorithm for the eigenvalues of A did not converge");
  }
  double max_abs = 0.0, min_abs = kInf, max_re = -kInf;
  for (const auto& p : poles) {
    max_abs = std::max(max_abs, std::abs(p));
    min_abs = std::min(min_abs, std::abs(p));
    max_re = std::max(max_re, p.real());
  }
  if (max_re >= -1000.0 * kEps * max_abs) return {kInf, kNaN, false, 0, true};

  Gain gain(fr, low, high);
  try {
    return LevelSets(fr, poles, sigma_d, min_abs, options, gain);
  } catch (const PoleOnAxis& p) {
    return {kInf, p.w, true, 0, true, gain.evaluations()};
  }
}

namespace {

// Steps 1-4 of HinfNorm on its balanced Hessenberg realisation `fr` with the poles of A.
HinfNormResult LevelSets(const FrequencyResponse& fr,
                         const std::vector<std::complex<double>>& poles, double sigma_d,
                         double min_abs, const HinfNormOptions& options, Gain& gain) {
  const double tol = options.relative_tolerance;
  const double low = options.frequency_low, high = options.frequency_high;
  const bool to_infinity = std::isinf(high);
  const Eigen::Index n = fr.hessenberg().rows();
  const Eigen::MatrixXd& a = fr.hessenberg();
  const Eigen::MatrixXd& b = fr.input_matrix();
  const Eigen::MatrixXd& c = fr.output_matrix();
  const Eigen::MatrixXd& d = fr.feedthrough();
  // Step 1: lower bound from D (w = inf; only when the band reaches infinity), DC (the low
  // band edge), the high band edge and the pole test frequencies (clamped into the band).
  Point best = to_infinity ? Point{kInf, sigma_d} : Point{high, gain(high)};
  double best_h = 0.0;  // bracket half-width for the local refinement at best.w
  if (const double g0 = gain(0.0); g0 > best.f) best = {0.0, g0};
  for (const std::complex<double>& p : RepresentativePoles(poles, options.max_test_frequencies)) {
    const double mag = std::abs(p);
    const double rat = std::abs(p.real()) / mag;
    const double wp = mag * std::sqrt(std::max(0.25, 1.0 - 2.0 * rat * rat));  // test frequency
    const double gp = gain(wp);
    if (gp > best.f) {
      best = {wp, gp};
      // The resonance of p is about |Re p| wide; keep the bracket within [1e-6, 0.1] wp.
      best_h = std::clamp(std::abs(p.real()), 1e-6 * wp, 0.1 * wp);
    }
  }
  if (best.f == 0.0) return {0.0, 0.0, true, 0, true};  // G == 0
  if (best.w > 0.0 && std::isfinite(best.w)) best = LocalMaximum(gain, best, best_h);

  // Steps 2-4: Hamiltonian level-set iteration.
  Eigen::MatrixXd F, G, Q, work_matrix;
  LowRank low_rank;
  Eigen::RealSchur<Eigen::MatrixXd> schur_h;  // sized on first use (dense path only)
  HessenbergEigenvalues hqr_h;
  std::vector<std::complex<double>> eig;
  eig.reserve(static_cast<std::size_t>(2 * n));
  std::vector<double> cand;
  cand.reserve(static_cast<std::size_t>(2 * n + 1));
  int iterations = 0;
  bool converged = false;
  while (iterations < options.max_iterations) {
    ++iterations;
    const double gamma = (1.0 + 2.0 * tol) * best.f;  // gamma = (1 + 2 tol) gamma_lb
    HamiltonianBlocks(a, b, c, d, gamma, F, G, Q, low_rank);
    // Symplectic scaling diag(I, beta I): G <- beta G, Q <- Q / beta, |G| = |Q| (same eigenvalues).
    const double gn = G.cwiseAbs().maxCoeff(), qn = Q.cwiseAbs().maxCoeff();
    if (gn > 0.0 && qn > 0.0) {
      const double beta = std::exp2(std::round(0.5 * std::log2(qn / gn)));  // exact power of 2
      G *= beta;
      Q /= beta;
      low_rank.gl *= beta;
      low_rank.qr /= beta;
    }
    // Step 3: candidate imaginary eigenvalues j w, w > 0, inside the band; the band edges
    // close the partition (between consecutive points sigma_max - gamma has one sign).
    cand.clear();
    cand.push_back(low);
    double norm1 = 0.0;
    // Squaring costs accuracy for |lambda| << |H|: w is then found to about eps (|H| / w)^2
    // relative. Use it only while that stays below kSquaredRelError at the smallest pole
    // modulus (the low end of the frequencies where sigma_max has structure).
    const double h_size =
        std::max({F.cwiseAbs().colwise().sum().maxCoeff(), G.cwiseAbs().colwise().sum().maxCoeff(),
                  Q.cwiseAbs().colwise().sum().maxCoeff()});
    const double ratio = h_size / min_abs;
    if (options.square_reduced && kEps * ratio * ratio <= kSquaredRelError) {
      // mu = lambda^2: lambda = j w <=> mu = -w^2 real negative. |Im mu| / |mu| = 2 |Re l| / |l|.
      SquaredHamiltonianEigenvalues(F, low_rank, work_matrix, hqr_h, eig, norm1);
      for (const auto& mu : eig) {
        if (mu.imag() < 0.0 || mu.real() >= 0.0) continue;
        if (std::abs(mu.imag()) <= 2.0 * kCandidateSector * std::abs(mu) + 100.0 * kEps * norm1) {
          cand.push_back(std::sqrt(-mu.real()));
        }
      }
    } else {
      HamiltonianEigenvaluesDense(F, G, Q, work_matrix, schur_h, eig, norm1);
      for (const auto& l : eig) {
        if (l.imag() <= 0.0) continue;
        if (std::abs(l.real()) <= kCandidateSector * std::abs(l) + 100.0 * kEps * norm1) {
          cand.push_back(l.imag());
        }
      }
    }
    cand.erase(std::remove_if(cand.begin() + 1, cand.end(),
                              [&](double w) { return !(w > low && w < high); }),
               cand.end());
    if (cand.size() == 1 && to_infinity) {
      converged = true;  // no imaginary eigenvalue: sigma_max < gamma for every w
      break;
    }
    if (!to_infinity) cand.push_back(high);
    std::sort(cand.begin(), cand.end());
    // Step 4: midpoints m_i = (w_i + w_{i+1}) / 2, verified by evaluation.
    Point mid_best{0.0, -1.0};
    double lo = 0.0, hi = 0.0;
    for (std::size_t i = 0; i + 1 < cand.size(); ++i) {
      const double m = 0.5 * (cand[i] + cand[i + 1]);
      const double gm = gain(m);
      if (gm > mid_best.f) {
        mid_best = {m, gm};
        lo = cand[i];
        hi = cand[i + 1];
      }
    }
    // gamma_lb <- max_i sigma_max(G(j m_i)), refined inside its interval by Brent.
    if (mid_best.f > best.f) best = BrentMaximise(gain, lo, hi, mid_best);
    if (!(best.f > gamma)) {
      // Every midpoint has sigma_max <= gamma: the candidates bound no interval where
      // sigma_max > gamma, so gamma_lb <= ||G||_inf <= gamma.
      converged = true;
      break;
    }
  }
  const double peak = std::isinf(best.w) ? best.w : std::clamp(best.w, low, high);
  return {best.f, peak, true, iterations, converged, gain.evaluations()};
}

}  // namespace

}  // namespace ftc::lti
