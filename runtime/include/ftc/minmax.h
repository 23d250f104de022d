// ftc/minmax.h - maximum and minimum as plain comparisons, which the compiler inlines
// (std::fmax/std::fmin are calls into libm on x86-64 unless -ffinite-math-only: 8 + 3 N calls
// per controller step).
//
//   max_of(x, y) = x if x > y or y is NaN, else y     min_of(x, y) = x if x < y or y is NaN, else y
//
// As std::fmax/std::fmin (C99 F.10.9.2-3): a NaN argument is ignored (the other one is returned;
// NaN if both are). For equal arguments (including +0 and -0) y is returned, as glibc's x86-64
// fmax/fmin (maxsd/minsd) do; the C standard leaves the sign of an equal zero unspecified.
#pragma once

namespace ftc {

template <typename S>
constexpr S max_of(S x, S y) {
  return (x > y || y != y) ? x : y;
}

template <typename S>
constexpr S min_of(S x, S y) {
  return (x < y || y != y) ? x : y;
}

}  // namespace ftc
