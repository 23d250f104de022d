#include "synth/lti/sparse_eigs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace ftc::lti {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// I + K T counts as singular (sigma an eigenvalue of A_cl) below this reciprocal condition.
constexpr double kMinCapacitanceRcond = 1e3 * kEps;

using CSparse = UmfpackComplexLu::SparseMatrix;

}  // namespace

SparseLowRankEigs::SparseLowRankEigs(const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& L,
                                     const Eigen::MatrixXd& R, std::complex<double> sigma,
                                     const SparseEigsOptions& options)
    : n_(static_cast<int>(A.rows())),
      m_(static_cast<int>(L.cols())),
      p_(static_cast<int>(R.rows())),
      sigma_(sigma),
      options_(options) {
  if (A.rows() != A.cols() || L.rows() != A.rows() || R.cols() != A.rows() || n_ == 0) {
    throw std::invalid_argument("SparseLowRankEigs: A must be square, L nx x m, R p x nx");
  }
  if (!std::isfinite(sigma.real()) || !std::isfinite(sigma.imag()) || options.wanted < 1 ||
      options.krylov_dim < 1 || options.max_krylov_dim < options.krylov_dim ||
      !(options.tolerance > 0.0)) {
    throw std::invalid_argument("SparseLowRankEigs: bad shift or options");
  }
  // N = A - sigma I on the pattern of A plus the whole diagonal.
  std::vector<Eigen::Triplet<std::complex<double>, int>> t;
  t.reserve(static_cast<std::size_t>(A.nonZeros() + n_));
  for (int j = 0; j < A.outerSize(); ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
    }
    t.emplace_back(j, j, -sigma);
  }
  CSparse N(n_, n_);
  N.setFromTriplets(t.begin(), t.end());  // duplicates (the diagonal) are summed
  N.makeCompressed();
  lu_ = std::make_unique<UmfpackComplexLu>(N);
  const std::vector<std::complex<double>> values(N.valuePtr(), N.valuePtr() + N.nonZeros());
  if (!lu_->Factor(values)) {
    throw EvaluatedAtPole("SparseLowRankEigs: sigma = " + std::to_string(sigma.real()) + " + " +
                              std::to_string(sigma.imag()) +
                              "j is an eigenvalue of A (singular sparse LU)",
                          sigma);
  }
  L_ = L.cast<std::complex<double>>();
  R_ = R.cast<std::complex<double>>();
  Y_.resize(n_, m_);
  for (int i = 0; i < m_; ++i) Y_.col(i) = lu_->Solve(L_.col(i));
  W_.resize(n_, p_);
  for (int i = 0; i < p_; ++i) W_.col(i) = lu_->SolveAdjoint(R_.row(i).adjoint());
  T_ = R_ * Y_;
  // A fixed pseudo-random start (mt19937's sequence is specified by the standard).
  std::mt19937 rng(2024u);
  start_.resize(n_);
  for (int i = 0; i < n_; ++i) start_(i) = static_cast<double>(rng()) / 4294967296.0 - 0.5;
  start_ /= start_.norm();
}

SparseLowRankEigs::~SparseLowRankEigs() = default;

SparseLowRankEigs::Arnoldi SparseLowRankEigs::Run(const Eigen::MatrixXd& K, bool adjoint, int k,
                                                  int& solves) const {
  const Eigen::MatrixXcd Kc = K.cast<std::complex<double>>();
  // Capacitance: I + K T for Op, its adjoint for Op^H.
  const Eigen::MatrixXcd S = Eigen::MatrixXcd::Identity(m_, m_) + Kc * T_;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> s_lu(adjoint ? Eigen::MatrixXcd(S.adjoint()) : S);
  if (m_ > 0 && !(s_lu.rcond() >= kMinCapacitanceRcond)) {
    throw EvaluatedAtPole("SparseLowRankEigs: the shift is an eigenvalue of A + L K R", sigma_);
  }
  const Eigen::MatrixXcd YK = adjoint ? Eigen::MatrixXcd(W_ * Kc.adjoint()) : Y_;
  auto op = [&](const Eigen::VectorXcd& x) -> Eigen::VectorXcd {
    ++solves;
    if (!adjoint) {
      Eigen::VectorXcd t = lu_->Solve(x);
      if (m_ > 0) t.noalias() -= Y_ * s_lu.solve(Kc * (R_ * t));
      return t;
    }
    Eigen::VectorXcd t = lu_->SolveAdjoint(x);
    if (m_ > 0) t.noalias() -= YK * s_lu.solve(L_.adjoint() * t);
    return t;
  };
  k = std::min(k, n_);
  Arnoldi a;
  a.basis.resize(n_, k + 1);
  a.hessenberg = Eigen::MatrixXcd::Zero(k + 1, k);
  a.basis.col(0) = start_;
  int built = k;
  for (int j = 0; j < k; ++j) {
    Eigen::VectorXcd w = op(a.basis.col(j));
    const double scale = w.norm();
    for (int pass = 0; pass < 2; ++pass) {
      const Eigen::VectorXcd h = a.basis.leftCols(j + 1).adjoint() * w;
      w.noalias() -= a.basis.leftCols(j + 1) * h;
      a.hessenberg.col(j).head(j + 1) += h;
    }
    const double beta = w.norm();
    a.hessenberg(j + 1, j) = beta;
    if (beta <= 1e3 * kEps * std::max(scale, 1e-300)) {  // an invariant subspace
      built = j + 1;
      a.last = 0.0;
      break;
    }
    a.basis.col(j + 1) = w / beta;
    a.last = beta;
  }
  a.basis.conservativeResize(n_, built);
  a.hessenberg = Eigen::MatrixXcd(a.hessenberg.topLeftCorner(built, built));
  return a;
}

RightmostEigen SparseLowRankEigs::Rightmost(const Eigen::MatrixXd& K, bool with_left) const {
  if (K.rows() != m_ || K.cols() != p_) {
    throw std::invalid_argument("SparseLowRankEigs::Rightmost: K must be " + std::to_string(m_) +
                                " x " + std::to_string(p_));
  }
  if (!K.allFinite()) throw std::invalid_argument("SparseLowRankEigs::Rightmost: K not finite");
  RightmostEigen out;
  int k = options_.krylov_dim;
  for (;;) {
    const Arnoldi a = Run(K, false, k, out.solves);
    const int built = static_cast<int>(a.hessenberg.cols());
    const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(a.hessenberg);
    const Eigen::VectorXcd theta = es.eigenvalues();
    std::vector<int> order(static_cast<std::size_t>(built));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int i, int j) { return std::abs(theta(i)) > std::abs(theta(j)); });
    const int wanted = std::min(options_.wanted, built);
    out.nearest.clear();
    out.residuals.clear();
    out.residual = 0.0;
    int best = order[0];
    for (int q = 0; q < wanted; ++q) {
      const int i = order[static_cast<std::size_t>(q)];
      const Eigen::VectorXcd s = es.eigenvectors().col(i).normalized();
      const double r = a.last * std::abs(s(built - 1)) / std::max(std::abs(theta(i)), 1e-300);
      out.residual = std::max(out.residual, r);
      out.nearest.push_back(sigma_ + 1.0 / theta(i));
      out.residuals.push_back(r);
      // The rightmost; between a conjugate pair the one with Im >= 0 (ties: nearer sigma).
      const std::complex<double> lam = sigma_ + 1.0 / theta(i);
      const std::complex<double> cur = sigma_ + 1.0 / theta(best);
      const double tie = 1e-12 * std::max(1.0, std::abs(lam));
      if (lam.real() > cur.real() + tie ||
          (std::abs(lam.real() - cur.real()) <= tie && lam.imag() > cur.imag() + tie)) {
        best = i;
      }
    }
    out.converged = out.residual <= options_.tolerance;
    if (out.converged || built < k || k >= std::min(options_.max_krylov_dim, n_)) {
      out.value = sigma_ + 1.0 / theta(best);
      out.right = (a.basis * es.eigenvectors().col(best)).normalized();
      if (!with_left) return out;
      // The left eigenvector: the Ritz vector of Op^H for the Ritz value nearest conj(theta).
      const Arnoldi b = Run(K, true, built, out.solves);
      const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eb(b.hessenberg);
      const std::complex<double> target = std::conj(theta(best));
      Eigen::Index j = 0;
      (eb.eigenvalues().array() - target).abs().minCoeff(&j);
      out.left = (b.basis * eb.eigenvectors().col(j)).normalized();
      const std::complex<double> yx = out.left.dot(out.right);  // y^H x
      const Eigen::VectorXcd ly = L_.adjoint() * out.left, rx = R_ * out.right;
      out.gradient.resize(m_, p_);
      for (int i = 0; i < m_; ++i) {
        for (int c = 0; c < p_; ++c) {
          out.gradient(i, c) = (std::conj(ly(i)) * rx(c) / yx).real();
        }
      }
      return out;
    }
    k = std::min({2 * k, options_.max_krylov_dim, n_});
  }
}

double SpectralRadiusBound(const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& L,
                           const Eigen::MatrixXd& R, const Eigen::MatrixXd& K) {
  double a1 = 0.0;
  Eigen::VectorXd rows = Eigen::VectorXd::Zero(A.rows());
  for (int j = 0; j < A.outerSize(); ++j) {
    double c = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      c += std::abs(it.value());
      rows[it.row()] += std::abs(it.value());
    }
    a1 = std::max(a1, c);
  }
  const double ainf = rows.size() > 0 ? rows.maxCoeff() : 0.0;
  return std::sqrt(a1 * ainf) + L.norm() * K.norm() * R.norm();
}

int CountWithConjugates(const std::vector<ShiftedEigenvalue>& found) {
  int count = 0;
  for (const ShiftedEigenvalue& f : found) count += f.value.imag() != 0.0 ? 2 : 1;
  return count;
}

std::vector<ShiftedEigenvalue> ScanRightEigenvalues(
    const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& L, const Eigen::MatrixXd& R,
    const Eigen::MatrixXd& K, double sigma, double radius, double threshold,
    const SparseEigsOptions& options, int per_decade, int stop_after, bool real_line) {
  if (per_decade < 1 || !std::isfinite(sigma) || !(radius >= 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("ScanRightEigenvalues: bad shift, radius or per_decade");
  }
  std::vector<ShiftedEigenvalue> found;
  // A converged Ritz value (relative residual r <= tolerance of theta = 1 / (lambda - s)) is
  // within about r |lambda - s| <= r (|lambda| + |s|) of an eigenvalue, so the scales below
  // include the shift: a value with |Im| below 1e-8 of it is taken as real, and two values
  // within 1e-6 of it as one.
  auto add = [&](std::complex<double> lambda, std::complex<double> shift) {
    const double scale = std::max({1.0, std::abs(lambda), std::abs(shift)});
    if (std::abs(lambda.imag()) <= 1e-8 * scale) lambda.imag(0.0);
    if (lambda.imag() < 0.0) lambda = std::conj(lambda);
    for (const ShiftedEigenvalue& f : found) {
      if (std::abs(f.value - lambda) <= 1e-6 * std::max(scale, std::abs(f.shift))) return;
    }
    found.push_back({lambda, shift});
  };
  auto done = [&] { return stop_after > 0 && CountWithConjugates(found) >= stop_after; };
  auto visit = [&](std::complex<double> shift) {
    try {
      const SparseLowRankEigs eigs(A, L, R, shift, options);
      const RightmostEigen e = eigs.Rightmost(K, false);
      for (std::size_t i = 0; i < e.nearest.size(); ++i) {
        if (e.nearest[i].real() > threshold && e.residuals[i] <= options.tolerance) {
          add(e.nearest[i], shift);
        }
      }
    } catch (const EvaluatedAtPole&) {
    }
  };
  visit(sigma);
  const double base = std::max(std::abs(sigma), 1.0);
  for (int k = 0; !done(); ++k) {
    const double w = base * std::pow(10.0, static_cast<double>(k) / per_decade);
    if (w > radius) break;
    visit(std::complex<double>(sigma, w));
    if (real_line && !done()) visit(std::complex<double>(sigma + w, 0.0));
  }
  return found;
}

}  // namespace ftc::lti
