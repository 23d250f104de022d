// ftc/mapping.h - normalised virtual inputs and the mapping to physical ones.
//
//   eq. (6):  v_bar = [T/m, (I_b^{-1} M^b)^T]^T
//   eq. (7):  v = Upsilon v_bar ,  Upsilon = diag(m, I_xx, I_yy, I_zz)   (assumption 1: I_b diagonal)
// The runtime uses the nominal Upsilon_0 from the header (kMass, kInertia); MRAC (mrac.h)
// compensates the mismatch with the true vehicle.
#pragma once

namespace ftc {

template <typename S>
class Mapping {
 public:
  constexpr Mapping(double mass, const double (&inertia)[3])
      : u_{static_cast<S>(mass), static_cast<S>(inertia[0]), static_cast<S>(inertia[1]),
           static_cast<S>(inertia[2])} {}

  /// eq. (7): v = Upsilon v_bar.
  constexpr void to_physical(const S (&vbar)[4], S (&v)[4]) const {
    for (int j = 0; j < 4; ++j) v[j] = u_[j] * vbar[j];
  }
  /// eq. (6): v_bar = Upsilon^{-1} v.
  constexpr void to_normalised(const S (&v)[4], S (&vbar)[4]) const {
    for (int j = 0; j < 4; ++j) vbar[j] = v[j] / u_[j];
  }
  constexpr S diag(int j) const { return u_[j]; }

 private:
  S u_[4];
};

}  // namespace ftc
