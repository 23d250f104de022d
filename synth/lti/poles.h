#pragma once
// Poles, damping and stability of a continuous-time LTI system dx/dt = A x + B u.
//
// The poles are the eigenvalues of A, computed by Eigen's real Schur / Francis QR iteration
// (Eigen::EigenSolver, eigenvalues only). They are returned in a deterministic order so that
// callers (goal evaluation, reports, golden files) see the same vector on every run:
//
//     ascending real part, then ascending imaginary part (exact lexicographic comparison).
//
// A complex-conjugate pair therefore appears as (a - jb, a + jb). Eigen computes the two
// members of a pair from one 2x2 Schur block, so they are exact conjugates of each other and
// adjacent in the sorted vector. The comparison has no tolerance: eigenvalues whose real parts
// agree in exact arithmetic (e.g. a real pole -1 and a pair -1 +- 2j) are ordered by their
// rounding errors, deterministically for a given A but not predictably.

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "synth/lti/state_space.h"

namespace ftc::lti {

// Eigenvalues of the square matrix A, sorted as described above. A 0 x 0 matrix gives an
// empty vector. Throws std::invalid_argument if A is not square or has a non-finite entry,
// lti::NumericalError (a std::runtime_error, numerical_error.h) if the QR iteration does not
// converge.
Eigen::VectorXcd Poles(const Eigen::MatrixXd& A);
Eigen::VectorXcd Poles(const StateSpace& sys);

// One pole with its damping ratio and natural frequency, as MATLAB/Octave `damp` reports them
// for a continuous-time system:
//
//     natural_frequency  wn   = |p|
//     damping            zeta = -cos(angle(p)) = -Re(p) / |p|        (p != 0)
//
// so a stable real pole has zeta = 1, an unstable real pole zeta = -1, a pole on the imaginary
// axis zeta = 0 and an unstable complex pole -1 < zeta < 0. For p = 0 MATLAB evaluates
// -cos(angle(0)) = -cos(0) = -1; we follow it: zeta = -1, wn = 0.
struct PoleInfo {
  std::complex<double> pole;
  double damping;
  double natural_frequency;
};

// Poles of A with damping and natural frequency, sorted by ascending natural frequency as
// MATLAB's damp does; ties (e.g. the two members of a conjugate pair) keep the order of Poles().
std::vector<PoleInfo> Damp(const Eigen::MatrixXd& A);
std::vector<PoleInfo> Damp(const StateSpace& sys);

// Spectral abscissa alpha(A) = max_i Re(lambda_i(A)). -infinity for a 0 x 0 matrix (a static
// gain has no pole, so any decay requirement holds).
double SpectralAbscissa(const Eigen::MatrixXd& A);
double SpectralAbscissa(const StateSpace& sys);

// True iff alpha(A) < -min_decay, i.e. every pole has Re(p) < -min_decay (strict; a pole on
// the boundary counts as unstable). min_decay = 0 is asymptotic stability. True for 0 x 0.
bool IsStable(const Eigen::MatrixXd& A, double min_decay = 0.0);
bool IsStable(const StateSpace& sys, double min_decay = 0.0);

// A bounded set of poles that stand for all of them where a method samples the frequency
// axis at pole frequencies (HinfNorm's test frequencies, SolveSof's grid): of `poles`, those
// with Im p >= 0, in their given order, while there are at most `cap` of them; otherwise at
// most `cap`, taken by increasing damping ratio zeta = |Re p| / |p| (stable order for ties),
// each skipped whose modulus lies within a factor 1 + min(zeta, 1/2) (zeta its own) of a pole
// taken before it: the taken pole then lies inside the skipped one's half-power band, about
// [|p| (1 - zeta), |p| (1 + zeta)] for a light damping, or within a factor 1.5 of it for a
// well-damped or real pole. A pole at 0 is taken at
// most once. Throws std::invalid_argument for cap < 0.
std::vector<std::complex<double>> RepresentativePoles(
    const std::vector<std::complex<double>>& poles, int cap);

// The minimum damping ratio min_i zeta_i over all poles (MATLAB convention above);
// +infinity for a 0 x 0 matrix.
double MinDamping(const Eigen::MatrixXd& A);

}  // namespace ftc::lti
