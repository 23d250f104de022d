#pragma once
// Polynomial gain surfaces: a fixed-structure gain scheduled on a scalar parameter gamma,
//
//     K(gamma) = sum_{j=0}^{d} K_j gamma^j,      K_j in R^{rows x cols},
//
// (the paper, section 3.1: K_x = K_x0 + K_x1 gamma_M + K_x2 gamma_M^2, and the affine surfaces
// of y-roll, z and psi). Every entry of every coefficient K_j is either free (a tunable
// parameter) or fixed; the paper fixes K_0 to the nominal pole-placement gains.
//
// Free parameters are numbered power-major, then row-major: (j, r, c) in lexicographic order,
// skipping fixed entries. At a design point gamma_m the gain is affine in the free
// parameters x (AffineGain), which is all the tuner needs to know about it.

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ftc::control {

// K(x) = K0 + sum_t x[param_t] * coeff_t * E(row_t, col_t): a gain affine in the parameters.
struct AffineGain {
  struct Term {
    int param;
    int row;
    int col;
    double coeff;
  };
  Eigen::MatrixXd K0;
  std::vector<Term> terms;

  Eigen::MatrixXd Evaluate(const Eigen::VectorXd& x) const;
  // df/dx from df/dK (same shape as K0): df/dx_i = sum over terms of i: coeff * dfdK(row, col).
  // `grad` must have the parameter count; the contribution is added to it.
  void AccumulateGradient(const Eigen::MatrixXd& dfdK, Eigen::VectorXd& grad) const;
};

class GainSurface {
 public:
  struct Slot {
    int power;
    int row;
    int col;
  };

  // All coefficients zero and free. Throws std::invalid_argument for rows, cols < 1 or
  // degree < 0.
  GainSurface(std::string name, int rows, int cols, int degree);

  const std::string& name() const { return name_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int degree() const { return degree_; }

  // Coefficient K_j (current values: fixed values and the current free values).
  const Eigen::MatrixXd& Coefficient(int power) const;
  void SetCoefficient(int power, const Eigen::MatrixXd& value);
  // Fixes (or frees) one entry; a fixed entry keeps its current value.
  void SetFixed(int power, int row, int col, bool fixed);
  void FixCoefficient(int power, const Eigen::MatrixXd& value);

  int NumFree() const { return static_cast<int>(slots_.size()); }
  const std::vector<Slot>& FreeSlots() const { return slots_; }
  Eigen::VectorXd FreeValues() const;
  void SetFreeValues(const Eigen::VectorXd& x);

  // K(gamma) by Horner's rule.
  Eigen::MatrixXd Evaluate(double gamma) const;
  // K(gamma) as an affine function of the free parameters, numbered from `first_param`.
  AffineGain AtGamma(double gamma, int first_param = 0) const;

 private:
  void RebuildSlots();
  void CheckIndex(int power, int row, int col) const;

  std::string name_;
  int rows_, cols_, degree_;
  std::vector<Eigen::MatrixXd> coefficients_;
  std::vector<Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>> fixed_;
  std::vector<Slot> slots_;
};

}  // namespace ftc::control
