#include "synth/goals/pole_goal.h"

#include <cmath>
#include <vector>

#include "synth/goals/evaluation_memo.h"

namespace ftc::goals {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Term { kDecay, kDamping, kFrequency };

struct Ratio {
  double value;
  Term term;
};

Ratio WorstTerm(std::complex<double> p, const PoleRegion& region) {
  const double re = p.real();
  const double mag = std::abs(p);
  if (!(re < 0.0)) return {kInf, Term::kDecay};
  Ratio worst{0.0, Term::kDecay};
  if (region.min_decay > 0.0) worst = {region.min_decay / (-re), Term::kDecay};
  if (region.min_damping > 0.0) {
    const double zeta = -re / mag;
    const double r = region.min_damping / zeta;
    if (r > worst.value) worst = {r, Term::kDamping};
  }
  if (std::isfinite(region.max_frequency) && region.max_frequency > 0.0) {
    const double r = mag / region.max_frequency;
    if (r > worst.value) worst = {r, Term::kFrequency};
  }
  return worst;
}

// dp/dK for the simple eigenvalue `index` of A_c = A + Bk K Ck:
// dp/dK(r, c) = (y^H Bk)_r (Ck x)_c with y^H the row `index` of V^{-1}.
Eigen::MatrixXcd EigenvalueGradient(const Eigen::EigenSolver<Eigen::MatrixXd>& eig,
                                    Eigen::Index index, const ClosedLoopStateMatrix& cl) {
  const Eigen::MatrixXcd V = eig.eigenvectors();
  Eigen::VectorXcd e = Eigen::VectorXcd::Zero(V.rows());
  e[index] = 1.0;
  // Row `index` of V^{-1}: V^T z = e.
  const Eigen::RowVectorXcd yH =
      Eigen::MatrixXcd(V.transpose()).partialPivLu().solve(e).transpose();
  const Eigen::VectorXcd x = V.col(index);
  const Eigen::RowVectorXcd a = yH * cl.Bk.cast<std::complex<double>>();
  const Eigen::VectorXcd b = cl.Ck.cast<std::complex<double>>() * x;
  return a.transpose() * b.transpose();
}

}  // namespace

namespace {

// The spectral abscissa without the memo.
SpectralAbscissaValue Abscissa(const GoalPlant& plant, const Eigen::MatrixXd& K,
                               bool with_gradient) {
  const ClosedLoopStateMatrix cl = ClosedLoopA(plant, K);
  SpectralAbscissaValue out;
  out.dK = Eigen::MatrixXd::Zero(K.rows(), K.cols());
  if (cl.A.rows() == 0) {
    out.value = -kInf;
    return out;
  }
  Eigen::EigenSolver<Eigen::MatrixXd> eig(cl.A, with_gradient);
  const Eigen::VectorXcd p = eig.eigenvalues();
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < p.size(); ++i) {
    if (p[i].real() > p[best].real() ||
        (p[i].real() == p[best].real() && p[i].imag() > p[best].imag())) {
      best = i;
    }
  }
  out.value = p[best].real();
  if (with_gradient) out.dK = EigenvalueGradient(eig, best, cl).real();
  return out;
}

}  // namespace

SpectralAbscissaValue ClosedLoopSpectralAbscissa(const GoalPlant& plant, const Eigen::MatrixXd& K,
                                                 bool with_gradient) {
  if (!plant.memo) return Abscissa(plant, K, with_gradient);
  const GoalValue v = plant.memo->Lookup(MemoKey(with_gradient ? 'A' : 'a', "", K), [&] {
    const SpectralAbscissaValue a = Abscissa(plant, K, with_gradient);
    return std::vector<GoalValue>{GoalValue{a.value, std::nan(""), a.dK}};
  })[0];
  return SpectralAbscissaValue{v.value, v.dK};
}

double PoleRatio(std::complex<double> p, const PoleRegion& region) {
  return WorstTerm(p, region).value;
}

PoleGoalValue EvaluatePoleGoal(const GoalPlant& plant, const PoleRegion& region,
                               const Eigen::MatrixXd& K, bool with_gradient) {
  const ClosedLoopStateMatrix cl = ClosedLoopA(plant, K);
  PoleGoalValue out;
  out.dK = Eigen::MatrixXd::Zero(K.rows(), K.cols());
  if (cl.A.rows() == 0) return out;
  Eigen::EigenSolver<Eigen::MatrixXd> eig(cl.A, with_gradient);
  const Eigen::VectorXcd poles = eig.eigenvalues();
  Eigen::Index worst_index = 0;
  Ratio worst{-1.0, Term::kDecay};
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    const Ratio r = WorstTerm(poles[i], region);
    // Ties between a conjugate pair: keep the one with Im >= 0, for determinism.
    if (r.value > worst.value || (r.value == worst.value && poles[i].imag() > 0.0)) {
      worst = r;
      worst_index = i;
    }
  }
  out.value = worst.value;
  out.worst_pole = poles[worst_index];
  if (!with_gradient || !std::isfinite(worst.value) || worst.value == 0.0) return out;

  const Eigen::MatrixXcd dp = EigenvalueGradient(eig, worst_index, cl);  // dp/dK, complex
  const std::complex<double> p = out.worst_pole;
  const double re = p.real(), im = p.imag(), mag = std::abs(p);
  const Eigen::MatrixXd dre = dp.real(), dim = dp.imag();
  switch (worst.term) {
    case Term::kDecay:  // f = d0 / (-re): df = d0 / re^2 dre
      out.dK = region.min_decay / (re * re) * dre;
      break;
    case Term::kDamping: {  // f = z0 |p| / (-re)
      const Eigen::MatrixXd dmag = (re * dre + im * dim) / mag;
      out.dK = region.min_damping * (dmag * (-re) + mag * dre) / (re * re);
      break;
    }
    case Term::kFrequency:  // f = |p| / wmax
      out.dK = (re * dre + im * dim) / (mag * region.max_frequency);
      break;
  }
  return out;
}

}  // namespace ftc::goals
