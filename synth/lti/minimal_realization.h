#pragma once
// Minimal realisation: the controllable and observable part of a state-space system, by
// orthogonal projections (the Kalman decomposition computed as in Varga, "Minimal realization
// procedures based on balancing and related techniques", 1991, with orthonormal Krylov bases
// in place of the staircase form; MATLAB's minreal without pole-zero cancellation).
//
//   1. Controllable subspace: an orthonormal basis Q_c of span[B, A B, ..., A^(n-1) B], built
//      one block at a time; a new direction is kept when its norm after orthogonalisation
//      against the basis (twice, classical Gram-Schmidt) exceeds tol * max(1, ||A||, ||B||).
//      Then (A, B, C) <- (Q_c^T A Q_c, Q_c^T B, C Q_c).
//   2. Observable subspace of the result, by duality on (A^T, C^T).
//
// The transfer function is unchanged: C (sI - A)^-1 B + D = C_m (sI - A_m)^-1 B_m + D for
// the returned system; the removed modes are exactly those that no input reaches or no
// output sees (to the relative tolerance `tol`). Used for the "stabilised dynamics" of a goal
// measured with loops opened: an opened loop leaves states that no controller can move (an
// integrator chain cut off from the feedback), whose eigenvalues say nothing about the goal.

#include "synth/lti/state_space.h"

namespace ftc::lti {

// Default relative rank tolerance of MinimalRealization.
inline constexpr double kMinimalRealizationTolerance = 1e-10;

StateSpace MinimalRealization(const StateSpace& sys, double tol = kMinimalRealizationTolerance);

}  // namespace ftc::lti
