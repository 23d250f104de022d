// ftc/lve.h - loss of actuator effectiveness (LAE) -> loss of virtual control effectiveness (LVE).
//
// Eq. (11) (hexacopter) and eq. (12) ("+" quadcopter), generalised to any rotor layout
// (docs/decisions.md, "LAE -> LVE"): for each row j of B_CA (T, L, M, N)
//   gamma_j = sum_i |B_ji| gamma_i / sum_i |B_ji| .
// The generated header carries the matrix (kLaeToLve); derive_lae_to_lve() computes it from B_CA
// for the generator and the tests. gamma_i = 0: healthy rotor, gamma_i = 1: rotor lost.
//
// Bad input: an LAE outside [0, 1] is clamped (kGammaClamped); a NaN/inf LAE keeps that rotor's
// previous value (kNonFiniteGamma). The LVE is clamped to [0, 1] as well.
#pragma once

#include <cmath>

#include "ftc/matrix.h"
#include "ftc/status.h"

namespace ftc {

/// Clamps g to [0, 1]; sets kGammaClamped in st if it had to.
template <typename S>
constexpr S clamp_unit(S g, Status& st) {
  if (g < S(0)) {
    st.set(StatusBit::kGammaClamped);
    return S(0);
  }
  if (g > S(1)) {
    st.set(StatusBit::kGammaClamped);
    return S(1);
  }
  return g;
}

/// The generalised eq. (11): W_ji = |B_ji| / sum_i |B_ji| (a row of zeros stays zero).
template <int N>
constexpr void derive_lae_to_lve(const double (&bca)[4][N], double (&w)[4][N]) {
  for (int j = 0; j < 4; ++j) {
    double s = 0.0;
    for (int i = 0; i < N; ++i) s += bca[j][i] < 0.0 ? -bca[j][i] : bca[j][i];
    for (int i = 0; i < N; ++i) {
      const double a = bca[j][i] < 0.0 ? -bca[j][i] : bca[j][i];
      w[j][i] = s > 0.0 ? a / s : 0.0;
    }
  }
}

template <typename S, int N>
class LveMap {
 public:
  explicit constexpr LveMap(const double (&w)[4][N]) : w_(Matrix<S, 4, N>::from(w)) {}

  /// lae_in: measured/estimated LAE (any values); lae_state: sanitised LAE kept between calls
  /// (in/out); lve: output in [0, 1]^4.
  [[nodiscard]] Status map(const S (&lae_in)[N], S (&lae_state)[N], S (&lve)[4]) const {
    Status st;
    for (int i = 0; i < N; ++i) {
      if (!std::isfinite(lae_in[i])) {
        st.set(StatusBit::kNonFiniteGamma);
        continue;  // keep lae_state[i]
      }
      lae_state[i] = clamp_unit(lae_in[i], st);
    }
    for (int j = 0; j < 4; ++j) {
      S s = S(0);
      for (int i = 0; i < N; ++i) s += w_.a[j][i] * lae_state[i];
      lve[j] = clamp_unit(s, st);
    }
    return st;
  }

 private:
  Matrix<S, 4, N> w_;
};

}  // namespace ftc
