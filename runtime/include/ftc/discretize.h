// ftc/discretize.h - zero-order-hold discretisation of x' = A x + B u (used for the MRAC
// reference model, eq. 21), computed once at construction, never in the step:
//   exp([A B; 0 0] dt) = [Ad Bd; 0 I] ,   x_{k+1} = Ad x_k + Bd u_k
// The matrix exponential uses scaling and squaring with a degree-16 Taylor polynomial after
// scaling the norm below 1/2 (truncation error < 0.5^17 / 17! relative), with a capped number
// of squarings. No heap: the augmented matrix lives on the stack.
#pragma once

#include <cmath>

#include "ftc/matrix.h"

namespace ftc {

template <typename S, int N>
Matrix<S, N, N> expm(const Matrix<S, N, N>& m) {
  S norm = S(0);  // induced 1-norm
  for (int j = 0; j < N; ++j) {
    S c = S(0);
    for (int i = 0; i < N; ++i) c += std::fabs(m.a[i][j]);
    norm = std::fmax(norm, c);
  }
  int squarings = 0;
  S scale = S(1);
  while (norm * scale > S(0.5) && squarings < 64) {
    scale *= S(0.5);
    ++squarings;
  }
  const Matrix<S, N, N> x = scale * m;
  Matrix<S, N, N> result = Matrix<S, N, N>::identity();
  Matrix<S, N, N> term = Matrix<S, N, N>::identity();
  for (int k = 1; k <= 16; ++k) {
    term = (S(1) / static_cast<S>(k)) * (term * x);
    result = result + term;
  }
  for (int k = 0; k < squarings; ++k) result = result * result;
  return result;
}

template <typename S, int N, int M>
struct Discrete {
  Matrix<S, N, N> ad;
  Matrix<S, N, M> bd;
};

template <typename S, int N, int M>
Discrete<S, N, M> zoh(const Matrix<S, N, N>& a, const Matrix<S, N, M>& b, S dt) {
  Matrix<S, N + M, N + M> aug = Matrix<S, N + M, N + M>::zero();
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) aug.a[i][j] = a.a[i][j] * dt;
    for (int j = 0; j < M; ++j) aug.a[i][N + j] = b.a[i][j] * dt;
  }
  const Matrix<S, N + M, N + M> e = expm(aug);
  Discrete<S, N, M> d{};
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) d.ad.a[i][j] = e.a[i][j];
    for (int j = 0; j < M; ++j) d.bd.a[i][j] = e.a[i][N + j];
  }
  return d;
}

}  // namespace ftc
