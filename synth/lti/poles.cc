#include "synth/lti/poles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "synth/lti/numerical_error.h"

namespace ftc::lti {
namespace {

void CheckSquareFinite(const Eigen::MatrixXd& A, const char* who) {
  if (A.rows() != A.cols()) {
    std::ostringstream s;
    s << who << ": A must be square, got " << A.rows() << " x " << A.cols();
    throw std::invalid_argument(s.str());
  }
  if (!A.allFinite()) throw std::invalid_argument(std::string(who) + ": A has a non-finite entry");
}

bool PoleLess(const std::complex<double>& a, const std::complex<double>& b) {
  if (a.real() != b.real()) return a.real() < b.real();
  return a.imag() < b.imag();
}

}  // namespace

Eigen::VectorXcd Poles(const Eigen::MatrixXd& A) {
  CheckSquareFinite(A, "Poles");
  if (A.rows() == 0) return Eigen::VectorXcd(0);
  Eigen::EigenSolver<Eigen::MatrixXd> eig(A, /*computeEigenvectors=*/false);
  if (eig.info() != Eigen::Success) {
    throw NumericalError("Poles: the real Schur (QR) iteration did not converge");
  }
  Eigen::VectorXcd p = eig.eigenvalues();
  std::sort(p.data(), p.data() + p.size(), PoleLess);
  return p;
}

Eigen::VectorXcd Poles(const StateSpace& sys) { return Poles(sys.A); }

std::vector<PoleInfo> Damp(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd p = Poles(A);
  std::vector<PoleInfo> info;
  info.reserve(static_cast<std::size_t>(p.size()));
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double wn = std::abs(p(i));  // wn = |p|
    // zeta = -cos(angle(p)) = -Re(p)/|p|; angle(0) = 0 gives zeta = -1 (MATLAB).
    const double zeta = wn > 0.0 ? -p(i).real() / wn : -1.0;
    info.push_back({p(i), zeta, wn});
  }
  std::stable_sort(info.begin(), info.end(), [](const PoleInfo& a, const PoleInfo& b) {
    return a.natural_frequency < b.natural_frequency;
  });
  return info;
}

std::vector<PoleInfo> Damp(const StateSpace& sys) { return Damp(sys.A); }

std::vector<std::complex<double>> RepresentativePoles(
    const std::vector<std::complex<double>>& poles, int cap) {
  if (cap < 0) throw std::invalid_argument("RepresentativePoles: need cap >= 0");
  std::vector<std::complex<double>> upper;
  for (const auto& p : poles)
    if (p.imag() >= 0.0) upper.push_back(p);
  if (static_cast<int>(upper.size()) <= cap) return upper;
  // |Re p| / |p|, and 1 for p = 0 (no resonance: the widest band).
  auto damping = [](const std::complex<double>& p) {
    const double m = std::abs(p);
    return m > 0.0 ? std::abs(p.real()) / m : 1.0;
  };
  std::stable_sort(upper.begin(), upper.end(),
                   [&](const auto& x, const auto& y) { return damping(x) < damping(y); });
  std::vector<std::complex<double>> kept;
  for (const auto& p : upper) {
    if (static_cast<int>(kept.size()) >= cap) break;
    const double band = std::log1p(std::min(damping(p), 0.5));
    const double m = std::abs(p);
    bool inside = false;
    for (const auto& k : kept) {
      const double mk = std::abs(k);
      // log(0 / 0) is NaN: two poles at the origin are the same frequency.
      inside = inside || (m == 0.0 && mk == 0.0) ||
               (m > 0.0 && mk > 0.0 && std::abs(std::log(m / mk)) <= band);
    }
    if (!inside) kept.push_back(p);
  }
  return kept;
}

double SpectralAbscissa(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd p = Poles(A);
  double alpha = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < p.size(); ++i) alpha = std::max(alpha, p(i).real());
  return alpha;
}

double SpectralAbscissa(const StateSpace& sys) { return SpectralAbscissa(sys.A); }

bool IsStable(const Eigen::MatrixXd& A, double min_decay) {
  return SpectralAbscissa(A) < -min_decay;
}

bool IsStable(const StateSpace& sys, double min_decay) { return IsStable(sys.A, min_decay); }

double MinDamping(const Eigen::MatrixXd& A) {
  double zmin = std::numeric_limits<double>::infinity();
  for (const PoleInfo& i : Damp(A)) zmin = std::min(zmin, i.damping);
  return zmin;
}

}  // namespace ftc::lti
