#pragma once
// Continuous-time linear time-invariant system in state-space form
//
//     dx/dt = A x + B u
//         y = C x + D u
//
// with x in R^nx, u in R^nu, y in R^ny. A static gain (nx = 0) is allowed: A is 0 x 0,
// B is 0 x nu and C is ny x 0. This is the plain data type every analysis routine in
// synth/lti takes; it owns no names (see interconnect.h for named signals).

#include <Eigen/Dense>
#include <string>

namespace ftc::lti {

struct StateSpace {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;
  Eigen::MatrixXd C;
  Eigen::MatrixXd D;

  int nx() const { return static_cast<int>(A.rows()); }
  int nu() const { return static_cast<int>(D.cols()); }
  int ny() const { return static_cast<int>(D.rows()); }
  bool IsSiso() const { return nu() == 1 && ny() == 1; }

  // Builds a system and checks the dimensions: A square nx x nx, B nx x nu, C ny x nx,
  // D ny x nu, every entry finite. Throws std::invalid_argument naming the offending
  // matrix and its size otherwise.
  static StateSpace Make(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
                         Eigen::MatrixXd D);

  // A static gain y = D u (no states).
  static StateSpace Gain(Eigen::MatrixXd D);

  // An empty string when the dimensions are consistent and every entry is finite,
  // else a description of the first problem found.
  std::string Validate() const;
};

}  // namespace ftc::lti
