// ftc/cholesky.h - in-place Cholesky factorisation A = L L^T of a small SPD matrix, and solves.
//
// Used for the fault-aware allocation (B W B^T)^{-1} and for the Kalman gains. A pivot at or below
// rel_tol * max(diag A) (or not finite) is reported as kSingular; the outputs are then not
// written, so the caller keeps its previous (safe) value.
#pragma once

#include <cmath>

#include "ftc/matrix.h"
#include "ftc/status.h"

namespace ftc {

template <typename S, int N>
struct Cholesky {
  Matrix<S, N, N> L = Matrix<S, N, N>::zero();  // lower triangle holds the factor

  /// Factors A = L L^T. rel_tol guards against (near-)singular A.
  [[nodiscard]] Status factor(const Matrix<S, N, N>& A, S rel_tol) {
    S dmax = S(0);
    for (int i = 0; i < N; ++i) dmax = std::fmax(dmax, std::fabs(A.a[i][i]));
    const S floor = rel_tol * dmax;
    Matrix<S, N, N> l = Matrix<S, N, N>::zero();
    for (int j = 0; j < N; ++j) {
      S d = A.a[j][j];
      for (int k = 0; k < j; ++k) d -= l.a[j][k] * l.a[j][k];
      if (!(d > floor) || !std::isfinite(d)) return Status(StatusBit::kSingular);
      const S ljj = std::sqrt(d);
      l.a[j][j] = ljj;
      for (int i = j + 1; i < N; ++i) {
        S s = A.a[i][j];
        for (int k = 0; k < j; ++k) s -= l.a[i][k] * l.a[j][k];
        l.a[i][j] = s / ljj;
      }
    }
    L = l;
    return Status();
  }

  /// Solves (L L^T) X = Bm for K right-hand sides.
  template <int K>
  Matrix<S, N, K> solve(const Matrix<S, N, K>& Bm) const {
    Matrix<S, N, K> x = Bm;
    for (int c = 0; c < K; ++c) {
      for (int i = 0; i < N; ++i) {  // forward: L y = b
        S s = x.a[i][c];
        for (int k = 0; k < i; ++k) s -= L.a[i][k] * x.a[k][c];
        x.a[i][c] = s / L.a[i][i];
      }
      for (int i = N - 1; i >= 0; --i) {  // backward: L^T x = y
        S s = x.a[i][c];
        for (int k = i + 1; k < N; ++k) s -= L.a[k][i] * x.a[k][c];
        x.a[i][c] = s / L.a[i][i];
      }
    }
    return x;
  }

  Matrix<S, N, N> inverse() const { return solve(Matrix<S, N, N>::identity()); }
};

}  // namespace ftc
