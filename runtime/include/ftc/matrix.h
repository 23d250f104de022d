// ftc/matrix.h - fixed-size dense matrix with storage in the object (PX4 matrix style).
//
// Sizes are template parameters, so a dimension mismatch does not compile. No heap, no
// exceptions; every operation is a plain loop the compiler unrolls for the small sizes used here.
#pragma once

#include <cmath>
#include <cstddef>

namespace ftc {

template <typename S, int R, int C>
struct Matrix {
  static_assert(R > 0 && C > 0, "Matrix dimensions must be positive");
  S a[R][C];

  constexpr S& operator()(int i, int j) { return a[i][j]; }
  constexpr const S& operator()(int i, int j) const { return a[i][j]; }
  constexpr S& operator[](int i) { return a[i][0]; }  // vector access (C == 1)
  constexpr const S& operator[](int i) const { return a[i][0]; }

  static constexpr Matrix zero() {
    Matrix m{};
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) m.a[i][j] = S(0);
    return m;
  }
  static constexpr Matrix identity() {
    Matrix m = zero();
    for (int i = 0; i < R && i < C; ++i) m.a[i][i] = S(1);
    return m;
  }
  /// Converts a generated double table (the header's constexpr arrays) to scalar S.
  static constexpr Matrix from(const double (&t)[R][C]) {
    Matrix m{};
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) m.a[i][j] = static_cast<S>(t[i][j]);
    return m;
  }
  constexpr Matrix<S, C, R> transpose() const {
    Matrix<S, C, R> t{};
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) t.a[j][i] = a[i][j];
    return t;
  }
};

template <typename S, int N>
using Vector = Matrix<S, N, 1>;

template <typename S, int R, int C, int K>
constexpr Matrix<S, R, K> operator*(const Matrix<S, R, C>& x, const Matrix<S, C, K>& y) {
  Matrix<S, R, K> r{};
  for (int i = 0; i < R; ++i)
    for (int k = 0; k < K; ++k) {
      S s = S(0);
      for (int j = 0; j < C; ++j) s += x.a[i][j] * y.a[j][k];
      r.a[i][k] = s;
    }
  return r;
}

template <typename S, int R, int C>
constexpr Matrix<S, R, C> operator+(const Matrix<S, R, C>& x, const Matrix<S, R, C>& y) {
  Matrix<S, R, C> r{};
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) r.a[i][j] = x.a[i][j] + y.a[i][j];
  return r;
}

template <typename S, int R, int C>
constexpr Matrix<S, R, C> operator-(const Matrix<S, R, C>& x, const Matrix<S, R, C>& y) {
  Matrix<S, R, C> r{};
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) r.a[i][j] = x.a[i][j] - y.a[i][j];
  return r;
}

template <typename S, int R, int C>
constexpr Matrix<S, R, C> operator*(S s, const Matrix<S, R, C>& x) {
  Matrix<S, R, C> r{};
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) r.a[i][j] = s * x.a[i][j];
  return r;
}

/// x * y^T for two column vectors.
template <typename S, int R, int C>
constexpr Matrix<S, R, C> outer(const Vector<S, R>& x, const Vector<S, C>& y) {
  Matrix<S, R, C> r{};
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) r.a[i][j] = x.a[i][0] * y.a[j][0];
  return r;
}

template <typename S, int R, int C>
constexpr bool all_finite(const Matrix<S, R, C>& x) {
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j)
      if (!std::isfinite(x.a[i][j])) return false;
  return true;
}

template <typename S, std::size_t N>
constexpr bool all_finite(const S (&x)[N]) {
  for (std::size_t i = 0; i < N; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

/// Symmetrises a square matrix in place: A <- (A + A^T) / 2 (keeps covariances symmetric).
template <typename S, int N>
constexpr void symmetrize(Matrix<S, N, N>& m) {
  for (int i = 0; i < N; ++i)
    for (int j = i + 1; j < N; ++j) {
      const S s = S(0.5) * (m.a[i][j] + m.a[j][i]);
      m.a[i][j] = s;
      m.a[j][i] = s;
    }
}

}  // namespace ftc
