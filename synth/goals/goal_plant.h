#pragma once
// The generalised plant of one goal at one design point, closed by a static controller.
//
//   P: inputs [w; u], outputs [z; y]   (w: nw exogenous inputs, u: nu controls,
//                                       z: nz goal outputs,     y: ny measurements)
//   u = K y   (K in R^{nu x ny}, positive-feedback convention of lft)
//
//   T(K) = P11 + P12 K (I - P22 K)^{-1} P21                                          (1)
//
// and, for a variation dK (d[(I - K P22)^{-1} K] = (I - K P22)^{-1} dK (I - P22 K)^{-1}):
//
//   dT = P12 (I - K P22)^{-1} dK (I - P22 K)^{-1} P21                                 (2)
//
// Only the controller changes during tuning, so P's frequency response is computed once per
// frequency and (1)-(2) cost a few small matrix products per evaluation. The closed-loop
// state matrix is A + B2 K (I - D22 K)^{-1} C2.

#include <Eigen/Dense>
#include <memory>
#include <utility>

#include "synth/lti/state_space.h"

namespace ftc::goals {

class EvaluationMemo;

struct GoalPlant {
  GoalPlant() = default;
  GoalPlant(lti::StateSpace plant, int exogenous_inputs, int goal_outputs)
      : P(std::move(plant)), nw(exogenous_inputs), nz(goal_outputs) {}

  lti::StateSpace P;
  int nw = 0;  // exogenous inputs (first nw inputs of P)
  int nz = 0;  // goal outputs (first nz outputs of P)
  // Optional: the goals on this plant and its spectral abscissa record their evaluations here
  // and replay recorded ones (evaluation_memo.h); copies of the plant share it. One memo per
  // problem: its keys do not name the plant, so a copy whose P changes must not keep it.
  // Null: none.
  std::shared_ptr<EvaluationMemo> memo;

  int nu() const { return P.nu() - nw; }
  int ny() const { return P.ny() - nz; }
};

// lft(P, K) in state space (the closed loop w -> z), for certification and reports.
// Throws std::invalid_argument when I - D22 K is singular.
lti::StateSpace CloseLoop(const GoalPlant& plant, const Eigen::MatrixXd& K);

// Closed-loop state matrix A + B2 K (I - D22 K)^{-1} C2 and the pieces of its derivative:
// dA_cl = Bk dK Ck with Bk = B2 (I - K D22)^{-1}, Ck = (I - D22 K)^{-1} C2.
struct ClosedLoopStateMatrix {
  Eigen::MatrixXd A;
  Eigen::MatrixXd Bk;
  Eigen::MatrixXd Ck;
};
ClosedLoopStateMatrix ClosedLoopA(const GoalPlant& plant, const Eigen::MatrixXd& K);

}  // namespace ftc::goals
